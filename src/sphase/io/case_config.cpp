#include "sphase/io/case_config.hpp"

#include <cmath>
#include <cstdlib>
#include <map>

#include "sphase/cases/expression.hpp"
#include "sphase/core/error.hpp"
#include "sphase/io/particle_output.hpp"

namespace sphase::io {

namespace {

const char* axis_name(int d) { return d == 0 ? "x" : (d == 1 ? "y" : "z"); }

BoundaryKind boundary_kind(const std::string& s) {
  if (s == "no_slip") return BoundaryKind::NoSlip;
  if (s == "free_slip") return BoundaryKind::FreeSlip;
  if (s == "periodic") return BoundaryKind::Periodic;
  return BoundaryKind::Open;
}

RegionConfig read_region(Table t, int dim, const std::map<std::string, int>& phase_index, bool is_part) {
  RegionConfig r;
  if (!is_part) {
    std::vector<std::string> names;
    for (const auto& [n, i] : phase_index) names.push_back(n);
    const std::string ph = t.choice("phase", names);
    r.phase = phase_index.at(ph);
  }
  const std::string shape = t.choice("shape", {"box", "ball", "below", "above", "union"});
  const auto n = static_cast<std::size_t>(dim);
  if (shape == "box") {
    r.shape = RegionConfig::Shape::Box;
    r.min = t.reals("min", n);
    r.max = t.reals("max", n);
    for (int d = 0; d < dim; ++d)
      if (r.max[d] <= r.min[d]) t.fail("max", std::string("must exceed 'min' along ") + axis_name(d));
  } else if (shape == "ball") {
    r.shape = RegionConfig::Shape::Ball;
    r.centre = t.reals("centre", n);
    r.radius = t.real("radius", {}, Range::positive());
  } else if (shape == "below" || shape == "above") {
    r.shape = shape == "below" ? RegionConfig::Shape::Below : RegionConfig::Shape::Above;
    r.height = t.string("height");
    std::vector<std::string> vars{"x"};
    if (dim == 3) vars.push_back("y");
    try {
      (void)cases::Expression::parse(r.height, vars);
    } catch (const Error& e) {
      t.fail("height", e.what());
    }
  } else {
    r.shape = RegionConfig::Shape::Union;
    for (Table part : t.array_of_tables("part")) r.parts.push_back(read_region(part, dim, phase_index, true));
    if (r.parts.empty()) t.fail("part", "a union needs at least one [[region.part]] table");
  }
  return r;
}

}  // namespace

SimulationConfig read_case(CaseDocument& doc) {
  SimulationConfig c;
  Table root = doc.root();
  c.name = root.string("name", std::string("case"));
  (void)root.string("description", std::string(""));
  c.dim = static_cast<int>(root.integer("dimension", {}, Range::between(2, 3)));
  const auto n = static_cast<std::size_t>(c.dim);

  // Domain and boundaries.
  Table dom = root.table("domain");
  c.domain_min = dom.reals("min", n);
  c.domain_max = dom.reals("max", n);
  for (int d = 0; d < c.dim; ++d)
    if (c.domain_max[d] <= c.domain_min[d]) dom.fail("max", std::string("must exceed 'min' along ") + axis_name(d));
  Table bnd = dom.table("boundary");
  const std::vector<std::string> kinds{"no_slip", "free_slip", "periodic", "open"};
  for (int d = 0; d < 3; ++d) c.boundary[d] = {BoundaryKind::Open, BoundaryKind::Open};
  for (int d = 0; d < c.dim; ++d) {
    const std::string lo = bnd.choice(std::string(axis_name(d)) + "_min", kinds);
    const std::string hi = bnd.choice(std::string(axis_name(d)) + "_max", kinds);
    if ((lo == "periodic") != (hi == "periodic"))
      bnd.fail(std::string(axis_name(d)) + "_max", std::string("periodic must be set on both sides of axis ") + axis_name(d));
    c.boundary[d] = {boundary_kind(lo), boundary_kind(hi)};
  }

  // Discretisation.
  Table part = root.table("particles");
  const bool has_spacing = part.has("spacing"), has_res = part.has("resolution");
  if (has_spacing == has_res)
    part.fail(has_spacing ? "resolution" : "spacing",
              "give exactly one of 'spacing' (particle spacing, m) or 'resolution' (particles along x)");
  if (has_spacing) c.dx = part.real("spacing", {}, Range::positive());
  else c.dx = (c.domain_max[0] - c.domain_min[0]) / static_cast<double>(part.integer("resolution", {}, Range::at_least(1)));
  for (int d = 0; d < c.dim; ++d) {
    const double cells = (c.domain_max[d] - c.domain_min[d]) / c.dx;
    if (std::abs(cells - std::round(cells)) > 1e-6 * std::max(1.0, cells))
      dom.fail("max", std::string("the domain length along ") + axis_name(d) + " (" +
                          std::to_string(c.domain_max[d] - c.domain_min[d]) + ") is not a whole number of particle spacings (dx = " +
                          std::to_string(c.dx) + ", " + std::to_string(cells) + " spacings)");
  }
  c.h_over_dx = part.real("smoothing_length_ratio", 1.5, Range::between(0.5, 4.0));
  const std::string kernel = part.choice("kernel", {"wendland_c2", "wendland_c4", "cubic_spline"}, std::string("wendland_c2"));
  c.kernel = kernel == "wendland_c2" ? KernelKind::WendlandC2 : (kernel == "wendland_c4" ? KernelKind::WendlandC4 : KernelKind::CubicSpline);
  const std::string density = part.choice("density", {"summation", "continuity"}, std::string("summation"));
  c.density = density == "summation" ? DensityMethod::Summation : DensityMethod::Continuity;
  const std::string pterm = part.choice("pressure_term", {"hu_adams2006", "density_weighted"}, std::string("hu_adams2006"));
  c.pressure_term = pterm == "hu_adams2006" ? PressureTerm::HuAdams2006 : PressureTerm::DensityWeighted;
  c.neighbor_skin = part.real("neighbor_skin", 0.15, Range::between(0.0, 1.0));

  // Phases, in file order.
  std::map<std::string, int> phase_index;
  for (Table ph : root.array_of_tables("phase")) {
    PhaseConfig p;
    p.name = ph.string("name");
    if (phase_index.count(p.name)) ph.fail("name", "phase '" + p.name + "' is defined twice");
    p.density = ph.real("density", {}, Range::positive());
    const bool dyn = ph.has("viscosity"), kin = ph.has("kinematic_viscosity");
    if (dyn && kin) ph.fail("kinematic_viscosity", "give either 'viscosity' (dynamic, Pa s) or 'kinematic_viscosity' (m^2/s), not both");
    if (kin) p.viscosity = ph.real("kinematic_viscosity", {}, Range::non_negative()) * p.density;
    else p.viscosity = ph.real("viscosity", 0.0, Range::non_negative());
    p.gamma = ph.real("gamma", 7.0, Range::at_least(1.0));
    phase_index[p.name] = static_cast<int>(c.phases.size());
    c.phases.push_back(p);
  }
  if (c.phases.empty()) root.fail("phase", "at least one [[phase]] table is required");
  SPHASE_REQUIRE(c.phases.size() < 256, "too many phases");

  // Equation of state.
  Table eos = root.table("eos");
  c.sound_speed = eos.real("sound_speed", {}, Range::positive());
  int densest = 0;
  for (std::size_t i = 0; i < c.phases.size(); ++i)
    if (c.phases[i].density > c.phases[densest].density) densest = static_cast<int>(i);
  std::vector<std::string> names;
  for (const auto& p : c.phases) names.push_back(p.name);
  c.reference_phase = phase_index.at(eos.choice("reference_phase", names, c.phases[densest].name));
  c.background_pressure = eos.real("background_pressure", 0.0, Range::non_negative());

  // Interfaces between phases.
  if (auto itf = root.optional_table("interface")) {
    c.interface_sharpness = itf->real("sharpness", 0.0, Range::non_negative());
    if (c.interface_sharpness > 0 && c.phases.size() < 2)
      itf->fail("sharpness", "the interface-sharpness force acts between phases: the case defines only one phase");
  }

  // Body force.
  if (auto bf = root.optional_table("body_force")) {
    c.gravity = bf->reals("gravity", n, std::vector<double>(n, 0.0));
    c.gravity_ramp_time = bf->real("ramp_time", 0.0, Range::non_negative());
    const std::string start = bf->choice("initial_pressure", {"auto", "uniform", "hydrostatic"}, "auto");
    if (start == "hydrostatic" && c.gravity_ramp_time > 0)
      bf->fail("initial_pressure", "initial_pressure = \"hydrostatic\" starts with the full gravity: set ramp_time = 0");
    // auto: hydrostatic when the full gravity acts from t = 0 along one axis that has walls
    // (a body force along a periodic axis drives a flow instead, as in Poiseuille flow).
    int axes = 0, axis = -1;
    for (std::size_t d = 0; d < n; ++d)
      if (c.gravity[d] != 0) { ++axes; axis = static_cast<int>(d); }
    const bool automatic = c.gravity_ramp_time == 0 && axes == 1 && c.boundary[axis][0] != BoundaryKind::Periodic;
    c.hydrostatic_start = start == "hydrostatic" || (start == "auto" && automatic);
  } else {
    c.gravity.assign(n, 0.0);
  }

  // Regions.
  for (Table r : root.array_of_tables("region")) c.regions.push_back(read_region(r, c.dim, phase_index, false));
  if (c.regions.empty()) root.fail("region", "at least one [[region]] table is required to place fluid");

  // Time.
  Table time = root.table("time");
  c.t_end = time.real("end", {}, Range::positive());
  c.cfl = time.real("cfl", 0.25, {0.0, 1.0, true, false});
  c.viscous_factor = time.real("viscous_factor", 0.125, {0.0, 1.0, true, false});
  c.force_factor = time.real("force_factor", 0.25, {0.0, 1.0, true, false});
  c.dt_max = time.real("max_dt", 0.0, Range::non_negative());
  c.max_steps = static_cast<long>(time.integer("max_steps", 0, Range::non_negative()));
  c.damping_until = time.real("damping_until", 0.0, Range::non_negative());
  c.damping_rate = time.real("damping_rate", 0.0, Range::non_negative());

  // Output.
  if (auto out = root.optional_table("output")) {
    c.output_interval = out->real("interval", c.t_end / 50, Range::positive());
    c.output_fields = out->strings("fields", c.output_fields, fluid_output_field_names());
    c.diagnostics_interval = out->real("diagnostics_interval", 0.0, Range::non_negative());
    c.checkpoint_interval = out->real("checkpoint_interval", 0.0, Range::non_negative());
    c.checkpoint_wall_interval = out->real("checkpoint_wall_interval", 0.0, Range::non_negative());
    c.write_vtk = out->boolean("vtk", true);
  } else {
    c.output_interval = c.t_end / 50;
  }

  // Stability guards.
  if (auto st = root.optional_table("stability")) {
    c.max_density_deviation = st->real("max_density_deviation", 0.5, Range::positive());
    c.dt_collapse_factor = st->real("dt_collapse_factor", 1e-4, Range::between(0.0, 1.0));
  }

  doc.check_all_used();
  return c;
}

LoadedCase load_case(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  CaseDocument doc = CaseDocument::load(file);
  doc.apply_overrides(overrides);
  LoadedCase lc;
  lc.config = read_case(doc);
  lc.resolved_toml = doc.resolved_toml();
  lc.source = file.string();
  return lc;
}

std::filesystem::path builtin_cases_dir() {
  if (const char* env = std::getenv("SPHASE_CASES_DIR")) return env;
  return std::filesystem::path(SPHASE_SOURCE_DIR) / "cases";
}

std::filesystem::path resolve_case(const std::string& name) {
  std::filesystem::path p(name);
  if (std::filesystem::is_regular_file(p)) return p;
  std::filesystem::path b = builtin_cases_dir() / name;
  if (b.extension() != ".toml") b += ".toml";
  if (std::filesystem::is_regular_file(b)) return b;
  throw Error("no case file '" + name + "' and no built-in case of that name (see 'sphase cases')");
}

}  // namespace sphase::io
