#pragma once
// Checkpoint files (HDF5): everything a run needs to continue bit for bit. Layout, format
// version 1:
//   /                attributes format = "sphase checkpoint", version, dimension, kernel, time,
//                    dt, dt_initial, step, list_builds, step_limit, next_output_index, threads,
//                    next_fluid_id, heat_in, boiling_* (BoilingTally; threads, next_fluid_id,
//                    heat_in and boiling_*: optional on
//                    reading; without next_fluid_id the next id is one above the largest,
//                    without heat_in the heat through the walls so far is unknown: NaN)
//   /parameters      string: the case's resolved parameters (TOML)
//   /fluid/<field>   one dataset per fluid field of particle_set.hpp that the run enables,
//                    [n] or [n][D], plus /fluid/x_at_build (positions at the last list build);
//                    n is the particle count at the time of writing (particles come and go)
//   /walls/<field>   one dataset per enabled wall field
// Written under a temporary name and renamed. Every error names the file.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "sphase/core/error.hpp"
#include "sphase/engine/solver_state.hpp"

namespace sphase::io {

inline constexpr int kCheckpointVersion = 1;

/// What a checkpoint holds besides the particles and the solver's scalars.
struct CheckpointInfo {
  int version = kCheckpointVersion;
  int dim = 0;
  std::string kernel;          // kernel name, e.g. "wendland_c2"
  std::string parameters;      // the case's resolved parameters (TOML); may be empty
  long next_output_index = 0;  // number of the next fluid_NNNNNN.vtp of the run's series
  int threads = 0;             // OpenMP threads of the run that wrote it (0: not recorded)
};

template <int D>
struct Checkpoint {
  CheckpointInfo info;
  SolverState<D> state;
};

namespace detail {

enum class Element { Float64, Int32, Int64 };

/// One dataset: `count` rows of `components` values.
struct ArrayRef {
  std::string group, name;
  Element type;
  int components;
  std::size_t count;
  const void* data;
};

struct Scalars {
  double time = 0, dt = 0, dt_initial = 0;
  long steps = 0, list_builds = 0;
  std::string step_limit;
  std::int64_t next_fluid_id = -1;  // -1: not recorded
  double heat_in = 0;  // the heat the energy equation took in since t = 0 [J] (NaN: not recorded)
  BoilingTally boiling{};  // optional on reading (0 where absent)
};

void write_checkpoint_file(const std::filesystem::path& file, const std::filesystem::path& previous,
                           const CheckpointInfo& info, const Scalars& scalars, const std::vector<ArrayRef>& arrays);

/// An open checkpoint file whose header has been read and checked (format, version).
class CheckpointReader {
 public:
  explicit CheckpointReader(const std::filesystem::path& file);
  ~CheckpointReader();
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;

  const CheckpointInfo& info() const { return info_; }
  const Scalars& scalars() const { return scalars_; }
  /// Whether dataset group/name exists.
  bool has(const std::string& group, const std::string& name) const;
  /// Rows of group/name (which must exist).
  std::size_t rows(const std::string& group, const std::string& name) const;
  /// Reads group/name into `out` (count × components values), checking type and shape.
  void read(const std::string& group, const std::string& name, Element type, int components, std::size_t count,
            void* out) const;
  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::filesystem::path file_;
  std::int64_t id_ = -1;
  CheckpointInfo info_;
  Scalars scalars_;
};

template <class T>
constexpr Element element_of() {
  if constexpr (std::is_same_v<T, std::int32_t>) return Element::Int32;
  else if constexpr (std::is_same_v<T, std::int64_t>) return Element::Int64;
  else return Element::Float64;
}

template <class Set>
void add_arrays(std::vector<ArrayRef>& out, const std::string& group, const Set& set) {
  set.for_each_field([&](const FieldInfo& f, const auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    out.push_back({group, std::string(f.name), element_of<T>(), sphase::components_of<T>(), v.size(), v.data()});
  });
}

/// Reads the fields the file holds (and enables exactly those); those in `required` must be there.
template <class Set>
void read_arrays(const CheckpointReader& r, const std::string& group, Set& set, FieldMask required) {
  const std::size_t n = r.rows(group, "x");
  FieldMask present = 0;
  std::size_t k = 0;
  set.for_each_declared_field([&](const FieldInfo& f, const auto&) {
    if (r.has(group, std::string(f.name))) present |= FieldMask{1} << k;
    else if ((required >> k) & 1) r.fail("lacks dataset '" + group + "/" + std::string(f.name) + "' (written by a different version of sphase?)");
    ++k;
  });
  set.enable(present);
  set.resize(n);
  set.for_each_field([&](const FieldInfo& f, auto& v) {
    using T = typename std::decay_t<decltype(v)>::value_type;
    r.read(group, std::string(f.name), element_of<T>(), sphase::components_of<T>(), n, v.data());
  });
}

}  // namespace detail

/// Writes `state` and `info` (its dim and version are filled in) to `file`, atomically. If
/// `previous` is not empty and `file` exists, the old file is renamed to `previous` just before
/// the new one takes its place.
template <int D>
void write_checkpoint(const std::filesystem::path& file, CheckpointInfo info, const SolverState<D>& state,
                      const std::filesystem::path& previous = {}) {
  info.version = kCheckpointVersion;
  info.dim = D;
  std::vector<detail::ArrayRef> arrays;
  detail::add_arrays(arrays, "fluid", state.fluid);
  arrays.push_back({"fluid", "x_at_build", detail::Element::Float64, D, state.x_at_build.size(), state.x_at_build.data()});
  detail::add_arrays(arrays, "walls", state.walls);
  const detail::Scalars sc{state.time,        state.dt, state.dt_initial, state.steps, state.list_builds,
                           step_limit_name(state.limit), state.fluid.next_id(), state.heat_in, state.boiling};
  detail::write_checkpoint_file(file, previous, info, sc, arrays);
}

/// Reads the header of a checkpoint (format, version, dimension, kernel, parameters, counters).
CheckpointInfo read_checkpoint_info(const std::filesystem::path& file);

/// Reads a whole checkpoint of a D-dimensional run with kernel `kernel` (error otherwise) that
/// holds at least the fields in `fluid_fields` and `wall_fields` (Solver::fluid_fields(cfg)).
template <int D>
Checkpoint<D> read_checkpoint(const std::filesystem::path& file, std::string_view kernel, FieldMask fluid_fields = 0,
                              FieldMask wall_fields = 0) {
  detail::CheckpointReader r(file);
  Checkpoint<D> c;
  c.info = r.info();
  if (c.info.dim != D)
    r.fail("holds a " + std::to_string(c.info.dim) + "-D run, but the case is " + std::to_string(D) + "-D");
  if (c.info.kernel != kernel)
    r.fail("was written with kernel '" + c.info.kernel + "', but the case uses '" + std::string(kernel) + "'");
  detail::read_arrays(r, "fluid", c.state.fluid, fluid_fields);
  c.state.x_at_build.resize(c.state.fluid.size());
  r.read("fluid", "x_at_build", detail::Element::Float64, D, c.state.fluid.size(), c.state.x_at_build.data());
  detail::read_arrays(r, "walls", c.state.walls, wall_fields);
  const detail::Scalars& sc = r.scalars();
  std::int64_t max_id = -1;
  for (std::int64_t id : c.state.fluid.id) max_id = std::max(max_id, id);
  c.state.fluid.set_next_id(sc.next_fluid_id >= 0 ? sc.next_fluid_id : max_id + 1);
  c.state.walls.set_next_id(static_cast<std::int64_t>(c.state.walls.size()));
  c.state.time = sc.time;
  c.state.dt = sc.dt;
  c.state.dt_initial = sc.dt_initial;
  c.state.steps = sc.steps;
  c.state.list_builds = sc.list_builds;
  c.state.heat_in = sc.heat_in;
  c.state.boiling = sc.boiling;
  bool known = false;
  for (StepLimit l : kAllStepLimits)
    if (sc.step_limit == step_limit_name(l)) {
      c.state.limit = l;
      known = true;
    }
  if (!known) r.fail("unknown step_limit '" + sc.step_limit + "'");
  return c;
}

}  // namespace sphase::io
