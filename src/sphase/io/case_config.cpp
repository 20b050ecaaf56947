#include "sphase/io/case_config.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <system_error>

#include "sphase/cases/expression.hpp"
#include "sphase/cases/lattice_fill.hpp"
#include "sphase/linear/sparse_solver.hpp"
#include "sphase/core/error.hpp"
#include "sphase/core/text.hpp"
#include "sphase/io/particle_output.hpp"
#include "sphase/io/system_limits.hpp"

namespace sphase::io {

namespace {

const char* axis_name(int d) { return d == 0 ? "x" : (d == 1 ? "y" : "z"); }

BoundaryKind boundary_kind(const std::string& s) {
  if (s == "no_slip") return BoundaryKind::NoSlip;
  if (s == "free_slip") return BoundaryKind::FreeSlip;
  if (s == "periodic") return BoundaryKind::Periodic;
  return BoundaryKind::Open;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

std::string full_precision(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::vector<std::string> coordinate_names(int dim) {
  return dim == 2 ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"x", "y", "z"};
}

/// A temperature given as a number or as an expression of `vars` (a string), as the text the
/// expression compiler takes; "" if the key is absent.
std::string temperature_text(Table& t, const std::string& key, const std::vector<std::string>& vars) {
  if (!t.has(key)) return "";
  if (!t.is_string(key)) return full_precision(t.real(key));
  const std::string text = t.string(key);
  try {
    (void)cases::Expression::parse(text, vars);
  } catch (const Error& e) {
    t.fail(key, e.what());
  }
  return text;
}

// The lattice's coordinates along each axis, where surfaces and level sets are evaluated.
struct LatticeColumns {
  std::array<std::vector<double>, 3> axis;
};

/// A surface f(x) or f(x, y) must be finite at every lattice column, or the region is undefined there.
void check_finite_surface(Table& t, const std::string& text, int dim, const LatticeColumns& cols) {
  std::vector<std::string> vars{"x"};
  if (dim == 3) vars.push_back("y");
  const auto f = cases::Expression::parse(text, vars);
  const std::size_t ny = dim == 3 ? cols.axis[1].size() : 1;
  for (std::size_t j = 0; j < ny; ++j)
    for (double x : cols.axis[0]) {
      std::array<double, 2> at{x, dim == 3 ? cols.axis[1][j] : 0.0};
      const double v = f(std::span<const double>(at.data(), static_cast<std::size_t>(dim - 1)));
      if (!std::isfinite(v))
        t.fail("height", "expression '" + excerpt(text) + "' is not finite (" + (std::isnan(v) ? "nan" : "inf") +
                             ") at the lattice point x = " + num(at[0]) + (dim == 3 ? ", y = " + num(at[1]) : "") +
                             "; the surface must be defined over the whole domain");
    }
}

/// A level-set surface f(x, y[, z]) must be finite at every lattice point.
void check_finite_level_set(Table& t, const std::string& text, int dim, const LatticeColumns& cols) {
  const auto f = cases::Expression::parse(text, coordinate_names(dim));
  const std::size_t nz = dim == 3 ? cols.axis[2].size() : 1;
  for (std::size_t k = 0; k < nz; ++k)
    for (double y : cols.axis[1])
      for (double x : cols.axis[0]) {
        std::array<double, 3> at{x, y, dim == 3 ? cols.axis[2][k] : 0.0};
        const double v = f(std::span<const double>(at.data(), static_cast<std::size_t>(dim)));
        if (!std::isfinite(v))
          t.fail("surface", "expression '" + excerpt(text) + "' is not finite (" + (std::isnan(v) ? "nan" : "inf") +
                                ") at the lattice point x = " + num(at[0]) + ", y = " + num(at[1]) +
                                (dim == 3 ? ", z = " + num(at[2]) : "") + "; the region must be defined over the whole domain");
      }
}

RegionConfig read_region(Table t, int dim, const std::map<std::string, int>& phase_index, bool is_part,
                         const LatticeColumns& cols, bool heat) {
  RegionConfig r;
  if (!is_part) {
    std::vector<std::string> names;
    for (const auto& [n, i] : phase_index) names.push_back(n);
    const std::string ph = t.choice("phase", names);
    r.phase = phase_index.at(ph);
    if (heat) {
      r.temperature = temperature_text(t, "temperature", coordinate_names(dim));
      if (!r.temperature.empty()) r.temperature_where = t.where("temperature");
    }
    else if (t.has("temperature"))
      t.fail("temperature", "an initial temperature needs heat transfer: add a [heat] table (docs/case-format.md)");
    if (t.has("velocity")) {
      r.velocity = t.strings("velocity");
      if (r.velocity.size() != static_cast<std::size_t>(dim))
        t.fail("velocity", "give " + std::to_string(dim) + " components, each a number or an expression of the coordinates in quotes, e.g. " +
                               (dim == 2 ? "[\"0.1\", \"0\"]" : "[\"0.1\", \"0\", \"0\"]"));
      for (const std::string& text : r.velocity) {
        try {
          (void)cases::Expression::parse(text, coordinate_names(dim));
        } catch (const Error& e) {
          t.fail("velocity", e.what());
        }
      }
      r.velocity_where = t.where("velocity");
    }
  }
  const std::string shape = t.choice("shape", {"box", "ball", "below", "above", "inside", "union"});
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
    check_finite_surface(t, r.height, dim, cols);
  } else if (shape == "inside") {
    r.shape = RegionConfig::Shape::Inside;
    r.surface = t.string("surface");
    try {
      (void)cases::Expression::parse(r.surface, coordinate_names(dim));
    } catch (const Error& e) {
      t.fail("surface", e.what());
    }
    check_finite_level_set(t, r.surface, dim, cols);
  } else {
    r.shape = RegionConfig::Shape::Union;
    for (Table part : t.array_of_tables("part")) r.parts.push_back(read_region(part, dim, phase_index, true, cols, heat));
    if (r.parts.empty()) t.fail("part", "a union needs at least one [[region.part]] table");
  }
  return r;
}

// ---------------------------------------------------------------- checks of derived quantities
// Inputs that parse and are in range can still make the run impossible: quantities derived from
// them that overflow in the physics, a run that cannot end, or a case larger than the memory.
// Each check names the input key at fault.

struct LatticeSize {
  std::array<long, 3> n{1, 1, 1};
  double points = 1;
};

std::string particles_key(bool has_spacing) { return has_spacing ? "spacing" : "resolution"; }

LatticeSize lattice_size(const SimulationConfig& c, Table& part, bool has_spacing) {
  LatticeSize l;
  for (int d = 0; d < c.dim; ++d) {
    l.n[static_cast<std::size_t>(d)] = std::lround((c.domain_max[d] - c.domain_min[d]) / c.dx);
    l.points *= static_cast<double>(l.n[static_cast<std::size_t>(d)]);
  }
  // Particle indices are 32-bit.
  if (!(l.points < 4.0e9))
    part.fail(particles_key(has_spacing), "gives " + num(l.points) + " lattice points (dx = " + num(c.dx) +
                                              "); sphase indexes at most 4e9 particles");
  return l;
}

constexpr double kLargest = 1e100;   // magnitudes whose products (ρ², p V², μ u / r) stay finite
constexpr double kSmallest = 1e-100;

/// Heat-transfer inputs and what the non-dimensional form derives from Ra and Pr, each error at the
/// key the user wrote.
void check_heat_magnitudes(const SimulationConfig& c, std::optional<Table>& heat, std::optional<Table>& nondim,
                           std::vector<Table>& phases) {
  if (!c.heat.enabled) return;
  const std::string beyond = " where the solver's products of enthalpies, conductivities and temperatures overflow; "
                             "choose units in which the values are moderate";
  if (nondim) {
    const HeatConfig& h = c.heat;
    if (h.rayleigh > kLargest) nondim->fail("rayleigh", num(h.rayleigh) + " is beyond 1e100," + beyond);
    if (h.prandtl > kLargest || h.prandtl < kSmallest) nondim->fail("prandtl", num(h.prandtl) + " is outside [1e-100, 1e100]," + beyond);
    if (h.rayleigh < kSmallest) nondim->fail("rayleigh", num(h.rayleigh) + " is below 1e-100," + beyond);
    const PhaseConfig& p = c.phases[0];
    const int up = c.dim - 1;
    const double L = c.domain_max[up] - c.domain_min[up];
    const double g = h.rayleigh * h.prandtl / (L * L * L);
    if (!(g <= kLargest) || !(g >= kSmallest))
      nondim->fail(h.rayleigh * h.prandtl > 1 ? "rayleigh" : "prandtl",
                   "gives the gravity Ra Pr / L^3 = " + num(g) + " (L = " + num(L) + ", the domain's height), outside [1e-100, 1e100]," + beyond);
    if (!(p.viscosity <= kLargest))
      nondim->fail("prandtl", "gives the viscosity Pr rho = " + num(p.viscosity) + " Pa s (rho = " + num(p.density) +
                                  " of phase '" + excerpt(p.name) + "'), beyond 1e100," + beyond);
    return;
  }
  for (std::size_t k = 0; k < c.phases.size(); ++k) {
    const PhaseConfig& p = c.phases[k];
    if (p.conductivity > kLargest) phases[k].fail("conductivity", num(p.conductivity) + " W/(m K) is beyond 1e100," + beyond);
    if (p.heat_capacity > kLargest || p.heat_capacity < kSmallest)
      phases[k].fail("heat_capacity", num(p.heat_capacity) + " J/(kg K) is outside [1e-100, 1e100]," + beyond);
    if (std::abs(p.expansion) > kLargest) phases[k].fail("thermal_expansion", num(p.expansion) + " 1/K is beyond 1e100," + beyond);
  }
  if (heat && std::abs(c.heat.reference_temperature) > kLargest)
    heat->fail("reference_temperature", num(c.heat.reference_temperature) + " K is beyond 1e100," + beyond);
}

void check_magnitudes(const SimulationConfig& c, Table& root, Table& dom, Table& eos, std::vector<Table>& phases,
                      std::optional<Table>& body_force) {
  (void)root;
  const std::string beyond = " where the solver's products of pressures, densities and speeds overflow; "
                             "choose units in which the values are moderate";
  for (int d = 0; d < c.dim; ++d) {
    if (std::abs(c.domain_min[d]) > kLargest) dom.fail("min", "coordinates beyond 1e100 m," + beyond);
    if (std::abs(c.domain_max[d]) > kLargest) dom.fail("max", "coordinates beyond 1e100 m," + beyond);
  }
  for (std::size_t k = 0; k < c.phases.size(); ++k) {
    const PhaseConfig& p = c.phases[k];
    if (p.density > kLargest || p.density < kSmallest)
      phases[k].fail("density", num(p.density) + " kg/m^3 is outside [1e-100, 1e100]," + beyond);
    const char* vkey = phases[k].has("kinematic_viscosity") ? "kinematic_viscosity" : "viscosity";
    if (p.viscosity > kLargest || p.viscosity / p.density > kLargest)
      phases[k].fail(vkey, "gives the dynamic viscosity " + num(p.viscosity) + " Pa s and kinematic viscosity " +
                               num(p.viscosity / p.density) + " m^2/s; beyond 1e100," + beyond);
    if (p.gamma > 1000) phases[k].fail("gamma", num(p.gamma) + " is above 1000, where (rho/rho0)^gamma overflows");
  }
  if (c.sound_speed > kLargest) eos.fail("sound_speed", num(c.sound_speed) + " m/s is beyond 1e100," + beyond);
  if (c.background_pressure > kLargest)
    eos.fail("background_pressure", num(c.background_pressure) + " Pa is beyond 1e100," + beyond);
  const PhaseConfig& ref = c.phases[static_cast<std::size_t>(c.reference_phase)];
  const double p0 = ref.density * c.sound_speed * c.sound_speed / ref.gamma;
  if (!(p0 <= kLargest)) {
    const std::string msg = "gives the reference pressure p0 = rho0 c^2 / gamma = " + num(p0) + " Pa (rho0 = " +
                            num(ref.density) + " of phase '" + excerpt(ref.name) + "', c = " + num(c.sound_speed) +
                            " m/s), beyond 1e100 Pa," + beyond;
    if (ref.density > c.sound_speed * c.sound_speed)
      phases[static_cast<std::size_t>(c.reference_phase)].fail("density", msg);
    eos.fail("sound_speed", msg);
  }
  for (std::size_t k = 0; k < c.phases.size(); ++k) {
    const double ck = std::sqrt(c.phases[k].gamma * p0 / c.phases[k].density);
    if (!(ck <= kLargest))
      phases[k].fail("density", "gives phase '" + excerpt(c.phases[k].name) + "' the sound speed sqrt(gamma p0 / rho0) = " +
                                    num(ck) + " m/s (p0 = " + num(p0) + " Pa), beyond 1e100 m/s," + beyond);
  }
  if (body_force)
    for (int d = 0; d < c.dim; ++d)
      if (std::abs(c.gravity[d]) > kLargest)
        body_force->fail("gravity", "components beyond 1e100 m/s^2," + beyond);
}

/// A wall temperature T(x, y[, z], t) must be finite on its side (at the lattice's coordinates
/// along the side and its ends) at t = 0 and at 64 times up to time.end: a pole there would
/// otherwise surface as a non-finite velocity a step later.
void check_wall_temperatures(const SimulationConfig& c) {
  if (!c.heat.enabled) return;
  for (int d = 0; d < c.dim; ++d)
    for (int side = 0; side < 2; ++side) {
      const ThermalWallConfig& w = c.heat.walls[static_cast<std::size_t>(d)][static_cast<std::size_t>(side)];
      if (w.kind != ThermalWallConfig::Kind::Temperature) continue;
      std::vector<std::string> vars = coordinate_names(c.dim);
      vars.push_back("t");
      const auto f = cases::Expression::parse(w.temperature, vars);
      // Coordinates along each axis: the side's own position along d, else the lattice's and the ends.
      std::array<std::vector<double>, 3> axis;
      for (int e = 0; e < c.dim; ++e) {
        if (e == d) { axis[e] = {side == 0 ? c.domain_min[e] : c.domain_max[e]}; continue; }
        const long n = std::lround((c.domain_max[e] - c.domain_min[e]) / c.dx);
        axis[e].push_back(c.domain_min[e]);
        for (long k = 0; k < n; ++k) axis[e].push_back(c.domain_min[e] + (k + 0.5) * c.dx);
        axis[e].push_back(c.domain_max[e]);
      }
      if (c.dim == 2) axis[2] = {0.0};
      constexpr int kTimes = 64;
      for (int it = 0; it <= kTimes; ++it) {
        const double t = c.t_end * it / kTimes;
        for (double z : axis[2])
          for (double y : axis[1])
            for (double x : axis[0]) {
              std::array<double, 4> at{x, y, z, t};
              if (c.dim == 2) at[2] = t;
              const double v = f(std::span<const double>(at.data(), static_cast<std::size_t>(c.dim + 1)));
              if (!(std::abs(v) <= kLargest))
                throw Error(w.where + ": expression '" + excerpt(w.temperature) + "' is " +
                            (std::isnan(v) ? std::string("not finite (nan)") : std::isinf(v) ? std::string("not finite (inf)") : num(v) + ", beyond 1e100 K,") +
                            " on the wall at x = " + num(x) + ", y = " + num(y) + (c.dim == 3 ? ", z = " + num(z) : std::string()) +
                            ", t = " + num(t) + "; a wall temperature must be finite (within 1e100) on its side from t = 0 to time.end");
            }
      }
    }
}

/// Runs whose intervals or length make them impossible to finish.
void check_run_length(const SimulationConfig& c, Table& time, std::optional<Table>& out, Table& part,
                      std::vector<Table>& phases, std::optional<Table>& body_force, bool has_spacing) {
  (void)part;
  (void)has_spacing;
  (void)body_force;
  if (c.projection_scheme()) return;  // no acoustic step to estimate the run's length by
  const PhaseConfig& ref = c.phases[static_cast<std::size_t>(c.reference_phase)];
  const double p0 = ref.density * c.sound_speed * c.sound_speed / ref.gamma;
  const double h = c.h_over_dx * c.dx;
  double c_max = 0, nu_max = 0;
  std::size_t kc = 0, kn = 0;
  for (std::size_t k = 0; k < c.phases.size(); ++k) {
    const double ck = std::sqrt(c.phases[k].gamma * p0 / c.phases[k].density);
    // A pseudo-fluid solid: its solid viscosity bounds the step where the solid is present.
    const double nu = std::max(c.phases[k].viscosity, c.phases[k].solid_is_pseudo_fluid() ? c.phases[k].viscosity_solid : 0.0) /
                      c.phases[k].density;
    if (ck > c_max) { c_max = ck; kc = k; }
    if (nu > nu_max) { nu_max = nu; kn = k; }
  }
  // The first time step as the solver computes it at rest (the body force may differ a little
  // with a hydrostatic start, which is all these estimates need).
  double dt0 = c.cfl * h / c_max;
  std::string limit = "acoustic limit cfl h / c, set by " +
                      (static_cast<int>(kc) == c.reference_phase ? std::string("eos.sound_speed")
                                                                 : phases[kc].path() + ".density");
  if (nu_max > 0 && c.viscous_factor * h * h / nu_max < dt0) {
    dt0 = c.viscous_factor * h * h / nu_max;
    limit = "viscous limit h^2 / nu, set by " + phases[kn].path() + "." +
            (c.phases[kn].solid_is_pseudo_fluid() ? "viscosity_solid"
             : phases[kn].has("kinematic_viscosity") ? "kinematic_viscosity" : "viscosity");
  }
  double g = 0;
  for (int d = 0; d < c.dim; ++d) g += c.gravity[d] * c.gravity[d];
  g = std::sqrt(g);
  if (g > 0 && c.force_factor * std::sqrt(h / g) < dt0) {
    dt0 = c.force_factor * std::sqrt(h / g);
    limit = "body-force limit sqrt(h / g), set by body_force.gravity";
  }
  if (c.heat.enabled) {
    double diffusion_time = std::numeric_limits<double>::infinity();  // min rho c / k
    std::size_t kk = 0;
    for (std::size_t k = 0; k < c.phases.size(); ++k) {
      // A material that melts: the larger conductivity and the smaller heat capacity of its states.
      const PhaseConfig& ph = c.phases[k];
      const double ck = ph.changes_phase() ? std::min(ph.heat_capacity, ph.heat_capacity_solid) : ph.heat_capacity;
      const double k_max = ph.changes_phase() ? std::max(ph.conductivity, ph.conductivity_solid) : ph.conductivity;
      if (k_max > 0 && ph.density * ck / k_max < diffusion_time) {
        diffusion_time = ph.density * ck / k_max;
        kk = k;
      }
    }
    const double dth = c.thermal_factor * h * h * diffusion_time;
    if (c.heat.conduction_only || dth < dt0) {
      dt0 = dth;
      limit = "thermal limit rho c h^2 / k, set by " + phases[kk].path() + ".conductivity";
    }
  }
  for (std::size_t q = 0; q < c.surface_tension.size(); ++q) {
    const SurfaceTensionConfig& st = c.surface_tension[q];
    if (!(st.coefficient > 0)) continue;
    const double rho_min = std::min(c.phases[st.phase_a].density, c.phases[st.phase_b].density);
    const double dc = 0.25 * std::sqrt(rho_min * h * h * h / (2 * pi * st.coefficient));
    if (dc < dt0) {
      dt0 = dc;
      limit = "capillary limit sqrt(rho h^3 / (2 pi sigma)), set by interface.surface_tension[" + std::to_string(q) + "].coefficient";
    }
  }
  if (c.dt_max > 0 && c.dt_max < dt0) {
    dt0 = c.dt_max;
    limit = "time.max_dt";
  }
  if (!(dt0 > 0) || !std::isfinite(dt0))
    time.fail("end", "the first time step dt0 is " + num(dt0) + " s (" + limit + "): the run cannot advance");

  // An interval far below the time step cuts every step to it: refused unless it gives few outputs.
  auto check_interval = [&](const char* key, double interval) {
    if (interval <= 0) return;
    const double outputs = c.t_end / interval;
    if (interval < 0.01 * dt0 && outputs > 1000) {
      const std::string msg = num(interval) + " s is below 1/100 of the first time step dt0 = " + num(dt0) +
                              " s: every step would be cut to it (" + num(outputs) +
                              " outputs up to time.end); use at least " + num(0.01 * dt0) + " s";
      if (out && out->has(key)) out->fail(key, msg);
      time.fail("end", std::string("gives the default output.") + key + " = time.end / 50 = " + msg);
    }
  };
  check_interval("interval", c.output_interval);
  check_interval("diagnostics_interval", c.diagnostics_interval);

  constexpr double kMaxSteps = 1e9;
  double steps = c.t_end / dt0 + c.t_end / c.output_interval +
                 (c.diagnostics_interval > 0 ? c.t_end / c.diagnostics_interval : 0);
  if (c.max_steps > 0) steps = std::min(steps, static_cast<double>(c.max_steps));
  if (!(steps <= kMaxSteps))
    time.fail("end", num(c.t_end) + " s needs about " + num(steps) + " time steps of dt0 = " + num(dt0) + " s (" +
                         limit + "), more than 1e9: the run would not end; reduce time.end, or bound the run with "
                         "time.max_steps");
}

/// A case larger than the memory this process may allocate is refused before anything is built.
void check_memory(const SimulationConfig& c, const LatticeSize& lattice, Table& part, bool has_spacing) {
  const MemoryLimit lim = memory_limit();
  if (lim.source.empty()) return;
  // Measured on the built-in cases: about 1 kB per particle in 2-D and 1.5 kB in 3-D (fields,
  // neighbour lists, cell lists), wall particles included.
  const double per_particle = c.dim == 2 ? 1000 : 1500;
  const double layers = cases::wall_layer_count(c);
  double with_walls = 1;
  for (int d = 0; d < c.dim; ++d) {
    double n = static_cast<double>(lattice.n[static_cast<std::size_t>(d)]);
    for (int side = 0; side < 2; ++side) {
      const BoundaryKind k = c.boundary[d][side];
      if (k == BoundaryKind::NoSlip || k == BoundaryKind::FreeSlip) n += layers;
    }
    with_walls *= n;
  }
  const double walls = with_walls - lattice.points;
  if ((lattice.points + walls) * per_particle <= lim.bytes) return;
  // The bound (every lattice point filled) does not fit: count the fluid (no allocation).
  const double fluid = static_cast<double>(c.dim == 2 ? cases::count_fluid<2>(c) : cases::count_fluid<3>(c));
  const double need = (fluid + walls) * per_particle;
  if (need <= lim.bytes) return;
  part.fail(particles_key(has_spacing), "the case needs about " + num(need / 1e9) + " GB (" + num(fluid) + " fluid and " +
                                            num(walls) + " wall particles at about " + num(per_particle / 1000) +
                                            " kB each), but this process can allocate about " + num(lim.bytes / 1e9) +
                                            " GB (" + lim.source + "); use fewer particles");
}

/// The [heat] table, the thermal wall conditions [domain.thermal] and the non-dimensional form.
void read_heat(SimulationConfig& c, Table& root, Table& dom, std::optional<Table>& heat, std::optional<Table>& nondim,
               std::optional<Table>& body_force, std::vector<Table>& phase_tables) {
  std::optional<Table> walls = dom.optional_table("thermal");
  if (!heat) {
    if (walls) dom.fail("thermal", "thermal wall conditions need heat transfer: add a [heat] table (docs/case-format.md)");
    return;
  }
  (void)root;
  HeatConfig& h = c.heat;
  h.enabled = true;
  const std::string b = heat->choice("buoyancy", {"none", "boussinesq", "reference_density"}, std::string("none"));
  h.buoyancy = b == "boussinesq" ? HeatConfig::Buoyancy::Boussinesq
                                 : (b == "reference_density" ? HeatConfig::Buoyancy::ReferenceDensity : HeatConfig::Buoyancy::None);
  h.reference_temperature = heat->real("reference_temperature", 0.0);
  h.initial_temperature = temperature_text(*heat, "initial_temperature", coordinate_names(c.dim));
  h.initial_temperature_where = heat->where(heat->has("initial_temperature") ? "initial_temperature" : "reference_temperature");
  if (h.initial_temperature.empty()) h.initial_temperature = full_precision(h.reference_temperature);
  h.conduction_only = heat->boolean("conduction_only", false);
  const std::string cond = heat->choice("conduction", {"cleary_monaghan1999", "cleary_monaghan1999_corrected"}, std::string("cleary_monaghan1999"));
  if (cond == "cleary_monaghan1999_corrected") {
    h.conduction = HeatConfig::Conduction::ClearyMonaghan1999Corrected;
    if (h.conduction_only)
      heat->fail("conduction", "\"cleary_monaghan1999_corrected\" corrects for particles the flow has moved off the lattice; a "
                               "conduction-only case keeps them on it (use \"cleary_monaghan1999\")");
    if (c.density != DensityMethod::Summation)
      heat->fail("conduction", "\"cleary_monaghan1999_corrected\" takes its temperature gradient from the number-density "
                               "summation's pass: set particles.density = \"summation\" (or use \"cleary_monaghan1999\")");
    for (const auto& p : c.phases)
      if (p.conductivity_follows_temperature())
        heat->fail("conduction", "\"cleary_monaghan1999_corrected\" has not been made for a conductivity that follows the "
                                 "temperature (phase '" + p.name + "' has a conductivity_law): use \"cleary_monaghan1999\"");
    if (c.phases.size() > 1)
      heat->fail("conduction", "\"cleary_monaghan1999_corrected\" is for one material: across a jump of conductivity the "
                               "temperature has a kink that its linear correction would smear; the case defines " +
                                   std::to_string(c.phases.size()) + " phases (use \"cleary_monaghan1999\")");
  }
  if (heat->has("weight") && h.buoyancy == HeatConfig::Buoyancy::None)
    heat->fail("weight", "applies to buoyancy = \"boussinesq\" or \"reference_density\" only");
  if (nondim && heat->has("weight")) heat->fail("weight", "the non-dimensional form (eq. 38) has no weight term; remove the key");
  // Read (and so stored with the run's parameters) only where it applies.
  h.weight = nondim ? false : (h.buoyancy != HeatConfig::Buoyancy::None ? heat->boolean("weight", true) : true);
  if (h.buoyancy == HeatConfig::Buoyancy::ReferenceDensity && c.projection_scheme())
    heat->fail("buoyancy", "\"reference_density\" acts through the equation of state, which the projection schemes do not "
                           "have (they keep the density at rho0): use buoyancy = \"boussinesq\" or scheme.name = \"wcsph\"");
  if (h.conduction_only && h.buoyancy != HeatConfig::Buoyancy::None)
    heat->fail("buoyancy", "a conduction-only case has no flow: remove buoyancy or conduction_only");

  if (nondim) {
    // Paper eqs. 37-40: lengths in units of L (the domain's extent along the vertical axis),
    // temperature T* = (T - T_c)/(T_h - T_c), a = k/(rho c) = 1, nu = Pr, g beta Delta T = Ra Pr / L^3.
    h.rayleigh = nondim->real("rayleigh", {}, Range::positive());
    h.prandtl = nondim->real("prandtl", {}, Range::positive());
    if (c.phases.size() != 1)
      phase_tables[1].fail("name", "heat.nondimensional describes one fluid: the case defines " +
                                       std::to_string(c.phases.size()) + " phases");
    if (h.buoyancy != HeatConfig::Buoyancy::Boussinesq)
      heat->fail("buoyancy", "heat.nondimensional is the Boussinesq form of eqs. 37-40: set buoyancy = \"boussinesq\"");
    if (body_force && body_force->has("gravity"))
      body_force->fail("gravity", "is set by heat.nondimensional (Ra Pr along -y in 2-D, -z in 3-D); remove it");
    h.weight = false;
    PhaseConfig& p = c.phases[0];
    p.heat_capacity = 1;
    p.conductivity = p.density;      // a = 1
    p.viscosity = h.prandtl * p.density;  // nu = Pr
    p.expansion = 1;                 // Delta T = 1
    const int up = c.dim - 1;
    const double L = c.domain_max[up] - c.domain_min[up];
    c.gravity.assign(static_cast<std::size_t>(c.dim), 0.0);
    c.gravity[up] = -h.rayleigh * h.prandtl / (L * L * L);
  }
  // A reference temperature that varies along g (physics/buoyancy/boussinesq.hpp): a
  // conservative body force, so it leaves the flow of a closed domain unchanged.
  if (heat->has("reference_temperature_gradient")) {
    const std::size_t n = static_cast<std::size_t>(c.dim);
    if (h.buoyancy != HeatConfig::Buoyancy::Boussinesq)
      heat->fail("reference_temperature_gradient", "applies to buoyancy = \"boussinesq\" only");
    std::vector<double> grad = heat->reals("reference_temperature_gradient", n, {}, Range::between(-1e100, 1e100));
    double g2 = 0, G2 = 0, gG = 0;
    for (std::size_t d = 0; d < n; ++d) {
      const double g = c.gravity.size() == n ? c.gravity[d] : 0;
      g2 += g * g; G2 += grad[d] * grad[d]; gG += g * grad[d];
    }
    if (G2 > 0 && g2 == 0)
      heat->fail("reference_temperature_gradient", "the case has no gravity: a reference temperature that varies has nothing to act along");
    if (G2 > 0 && std::abs(gG * gG - g2 * G2) > 1e-12 * g2 * G2)
      heat->fail("reference_temperature_gradient", "must be parallel to the gravity (a component along it only): across it the "
                                                   "buoyancy of T_ref would not be the gradient of a potential and would drive a flow");
    for (std::size_t d = 0; d < n && G2 > 0; ++d) {
      if (grad[d] != 0 && c.boundary[d][0] == BoundaryKind::Periodic)
        heat->fail("reference_temperature_gradient", std::string("has a component along the periodic ") + "xyz"[d] +
                                                         " axis, where T_ref would jump at the seam");
      if (c.boundary[d][0] == BoundaryKind::Open || c.boundary[d][1] == BoundaryKind::Open)
        heat->fail("reference_temperature_gradient", "needs a closed domain (walls or periodic sides): at a free surface the "
                                                     "hydrostatic pressure it removes is part of the flow");
    }
    if (G2 > 0) h.reference_temperature_gradient = grad;
  }
  // The non-dimensional form starts in hydrostatic balance with its buoyancy when the
  // vertical axis has walls (docs/heat-transfer.md); body_force.initial_pressure decides otherwise.
  if (nondim && !(body_force && body_force->has("initial_pressure")))
    c.hydrostatic_start = c.boundary[static_cast<std::size_t>(c.dim - 1)][0] != BoundaryKind::Periodic;

  bool any_k = false;
  for (const auto& p : c.phases) any_k = any_k || p.conductivity > 0;
  if (h.conduction_only && !any_k)
    phase_tables[0].fail("conductivity", "a conduction-only case needs a phase with a conductivity above 0");

  // Thermal wall conditions, per wall side.
  const char* sides[] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};
  for (int d = 0; d < c.dim; ++d)
    for (int side = 0; side < 2; ++side) {
      const std::string key = sides[2 * d + side];
      if (!walls || !walls->has(key)) continue;
      const BoundaryKind flow = c.boundary[d][side];
      if (flow == BoundaryKind::Periodic)
        walls->fail(key, "this side is periodic (domain.boundary." + key + "): the temperature is periodic too; remove the key");
      if (flow == BoundaryKind::Open)
        walls->fail(key, "this side is open (domain.boundary." + key + "): it has no wall particles to carry a thermal condition");
      ThermalWallConfig& w = h.walls[d][side];
      if (walls->is_string(key)) {
        const std::string v = walls->string(key);
        if (v != "adiabatic")
          walls->fail(key, "must be \"adiabatic\", {temperature = ...} or {heat_flux = ...} (got \"" + excerpt(v) + "\")");
        w.kind = ThermalWallConfig::Kind::Adiabatic;
      } else if (walls->is_table(key)) {
        Table t = walls->table(key);
        const bool has_t = t.has("temperature"), has_q = t.has("heat_flux");
        if (has_t == has_q)
          walls->fail(key, "give exactly one of {temperature = T or \"expression of x, y[, z], t\"} or {heat_flux = q (W/m^2 into the fluid)}");
        if (has_t) {
          w.kind = ThermalWallConfig::Kind::Temperature;
          std::vector<std::string> vars = coordinate_names(c.dim);
          vars.push_back("t");
          w.temperature = temperature_text(t, "temperature", vars);
          w.where = t.where("temperature");
        } else {
          w.kind = ThermalWallConfig::Kind::HeatFlux;
          w.heat_flux = t.real("heat_flux", {}, Range::between(-kLargest, kLargest));
        }
      } else {
        walls->fail(key, "must be \"adiabatic\", {temperature = ...} or {heat_flux = ...}");
      }
    }
  if (walls)
    for (int d = c.dim; d < 3; ++d)
      for (int side = 0; side < 2; ++side)
        if (walls->has(sides[2 * d + side]))
          walls->fail(sides[2 * d + side], "a " + std::to_string(c.dim) + "-D case has no such side");
}

/// A property that follows the temperature, given as points: `temperature` (strictly
/// increasing) and `values_key` (positive), piecewise linear between them.
void read_piecewise_law(Table& law, const char* values_key, const char* what, const char* unit, const char* why_positive,
                        std::vector<Real>& t, std::vector<Real>& v) {
  t = law.reals("temperature", {}, {}, Range::between(-kLargest, kLargest));
  v = law.reals(values_key, t.size(), {}, Range::between(0.0, kLargest));
  if (t.size() < 2) law.fail("temperature", std::string("give at least two points of ") + what);
  for (std::size_t q = 1; q < t.size(); ++q)
    if (!(t[q] > t[q - 1]))
      law.fail("temperature", "the temperatures must increase strictly (" + num(t[q - 1]) + " then " + num(t[q]) + ")");
  for (double x : v)
    if (!(x > 0)) law.fail(values_key, std::string("the values must be positive (") + why_positive + "): " + num(x) + " " + unit);
}

/// [[interface.surface_tension]] entries (phases = ["a", "b"], coefficient = σ) and the model keys.
void read_surface_tension(Table& itf, SimulationConfig& c, const std::vector<std::string>& names,
                          const std::map<std::string, int>& phase_index) {
  std::vector<Table> pairs = itf.array_of_tables("surface_tension");
  const std::string model =
      itf.choice("surface_tension_model", {"csf_morris2000", "capillary_stress_hu_adams2006"}, std::string("csf_morris2000"));
  c.surface_tension_model =
      model == "csf_morris2000" ? SurfaceTensionModel::CsfMorris2000 : SurfaceTensionModel::CapillaryStressHuAdams2006;
  c.normal_threshold = itf.real("normal_threshold", 0.01, {0.0, 1.0, true, false});
  if (pairs.empty())
    for (const char* k : {"surface_tension_model", "normal_threshold"})
      if (itf.has(k)) itf.fail(k, "is used only with surface tension: add an [[interface.surface_tension]] table, or remove the key");
  for (Table t : pairs) {
    if (c.phases.size() < 2) t.fail("phases", "surface tension acts between phases: the case defines only one phase");
    const std::vector<std::string> ph = t.strings("phases", {}, names);
    if (ph.size() != 2 || ph[0] == ph[1]) t.fail("phases", "give two different phase names, e.g. phases = [\"liquid\", \"gas\"]");
    SurfaceTensionConfig st;
    st.phase_a = phase_index.at(ph[0]);
    st.phase_b = phase_index.at(ph[1]);
    st.coefficient = t.real("coefficient", {}, Range::between(0.0, kLargest));
    // One coefficient per phase pair, for any number of phases (the CSF force of each pair acts
    // on the particles of its two phases).
    for (const auto& other : c.surface_tension)
      if ((other.phase_a == st.phase_a && other.phase_b == st.phase_b) || (other.phase_a == st.phase_b && other.phase_b == st.phase_a))
        t.fail("phases", "the phase pair '" + ph[0] + "', '" + ph[1] + "' is given twice (one coefficient per pair)");
    if (!c.surface_tension.empty() && c.surface_tension_model == SurfaceTensionModel::CapillaryStressHuAdams2006)
      t.fail("phases", "the capillary stress (surface_tension_model = \"capillary_stress_hu_adams2006\") is implemented for one "
                       "phase pair; a second pair is given: use \"csf_morris2000\"");
    if (st.coefficient > 0 && c.density != DensityMethod::Summation)
      t.fail("coefficient", "surface tension needs particles.density = \"summation\" (the smoothed colour is taken in "
                            "the number-density pass)");
    c.surface_tension.push_back(st);
  }
}

}  // namespace

SimulationConfig read_case(CaseDocument& doc) {
  SimulationConfig c;
  Table root = doc.root();
  c.name = root.string("name", std::string("case"));
  {
    // The name is the default output folder output/<name>: one plain folder name.
    bool plain = !c.name.empty() && c.name.size() <= 64 && c.name.front() != '.' && c.name.front() != '-';
    for (char ch : c.name)
      plain = plain && ((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                        ch == '_' || ch == '-' || ch == '.');
    if (!plain)
      root.fail("name", "must be 1 to 64 letters, digits, '_', '-' or '.', not starting with '.' or '-' (it names "
                        "the default output folder output/<name>); got \"" + excerpt(c.name) + "\"");
  }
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
  if (!has_spacing && !has_res)
    for (const char* k : {"resolution", "spacing"})
      if (auto typo = part.unknown_key_like(k))
        part.fail(k, "give exactly one of 'spacing' or 'resolution'; the unknown key '" + *typo +
                         " is probably meant: did you mean '" + k + "'?");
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
  const std::string pterm = part.choice("pressure_term", {"hu_adams2006", "density_weighted", "difference"}, std::string("hu_adams2006"));
  c.pressure_term = pterm == "hu_adams2006" ? PressureTerm::HuAdams2006
                                            : (pterm == "density_weighted" ? PressureTerm::DensityWeighted : PressureTerm::Difference);
  const std::string vterm = part.choice("viscous_term", {"hu_adams2006", "full_stress"}, std::string("hu_adams2006"));
  c.viscous_term = vterm == "full_stress" ? ViscousTerm::FullStress : ViscousTerm::HuAdams2006;
  if (c.viscous_term == ViscousTerm::FullStress && c.density != DensityMethod::Summation)
    part.fail("viscous_term", "\"full_stress\" needs the number-density summation (density = \"summation\"): its gradient pass "
                              "runs over the pairs the density pass keeps");
  c.neighbor_skin = part.real("neighbor_skin", 0.15, Range::between(0.0, 1.0));
  const std::string shifting = part.choice("shifting", {"none", "fickian"}, std::string("none"));
  c.shifting = shifting == "fickian" ? ShiftingKind::Fickian : ShiftingKind::None;
  if (c.shifting == ShiftingKind::Fickian) {
    c.shifting_coefficient = part.real("shifting_coefficient", 2.0, {0.0, 100.0, true, false});
    if (c.density != DensityMethod::Summation)
      part.fail("shifting", "particle shifting needs the number-density summation (density = \"summation\"): the continuity "
                            "form would carry the density of the unshifted position");
  } else if (part.has("shifting_coefficient")) {
    part.fail("shifting_coefficient", "is used only with shifting = \"fickian\"");
  }

  // Scheme: weakly compressible (default) or a projection.
  if (auto sch = root.optional_table("scheme")) {
    const std::string name = sch->choice("name", {"wcsph", "isph_pps", "isph_gps"}, std::string("wcsph"));
    c.scheme = name == "isph_pps" ? SchemeKind::ProjectionPps : (name == "isph_gps" ? SchemeKind::ProjectionGps : SchemeKind::WcsphHuAdams2006);
    if (!c.projection_scheme()) {
      for (const char* k : {"density_correction", "pressure_solver", "pressure_filter"})
        if (sch->has(k)) sch->fail(k, "is used only by the projection schemes (scheme.name = \"isph_pps\" or \"isph_gps\")");
    } else {
      c.projection.density_correction = sch->boolean("density_correction", false);
      if (c.scheme == SchemeKind::ProjectionGps)
        c.projection.pressure_filter = sch->real("pressure_filter", 0.05, Range::between(0.0, 1.0));
      else if (sch->has("pressure_filter"))
        sch->fail("pressure_filter", "is used only by scheme.name = \"isph_gps\", whose pressure accumulates over the steps; "
                                     "\"isph_pps\" solves for the pressure afresh every step");
      c.projection.solver = std::string(linear::method_name(linear::default_method(c.dim)));
      if (auto ps = std::optional<Table>(sch->table_or_empty("pressure_solver"))) {
        std::vector<std::string> methods;
        for (auto m : linear::method_names()) methods.emplace_back(m);
        c.projection.solver = ps->choice("method", methods, c.projection.solver);
        c.projection.tolerance = ps->real("tolerance", 1e-8, {0.0, 0.1, true, false});
        c.projection.max_iterations = static_cast<int>(ps->integer("max_iterations", 1000, Range::between(1, 1000000)));
        c.projection.ilut_drop = ps->real("ilut_drop_tolerance", 1e-3, Range::between(0.0, 1.0));
        c.projection.ilut_fill = static_cast<int>(ps->integer("ilut_fill_factor", 4, Range::between(1, 100)));
        c.projection.preconditioner_reuse = static_cast<int>(ps->integer("preconditioner_reuse", 1, Range::between(1, 1000)));
        if (!linear::method_available(*linear::parse_method(c.projection.solver)))
          ps->fail("method", "\"" + c.projection.solver + "\" needs hypre, which this build of sphase was made without: install "
                   "libhypre-dev (scripts/install-deps.sh) and rebuild, or choose another method");
        if (c.projection.solver == "bicgstab_boomeramg")
          c.projection.amg_strong_threshold = ps->real("amg_strong_threshold", 0.25, {0.0, 1.0, true, true});
        else if (ps->has("amg_strong_threshold"))
          ps->fail("amg_strong_threshold", "is used only with method = \"bicgstab_boomeramg\"");
      }
      if (c.density != DensityMethod::Summation)
        part.fail("density", "the projection schemes use the number-density summation (eq. 14): remove the key or set \"summation\"");
      for (int d = 0; d < c.dim; ++d)
        for (int side = 0; side < 2; ++side)
          if (c.boundary[d][side] == BoundaryKind::Open)
            bnd.fail(std::string(axis_name(d)) + (side ? "_max" : "_min"),
                     "is open, which makes a free surface; the projection schemes need walls or periodic sides (a free "
                     "surface is not supported yet: use scheme.name = \"wcsph\")");
    }
  }

  // Heat transfer is on when the case has a [heat] table (read below, after the phases).
  std::optional<Table> heat = root.optional_table("heat");
  std::optional<Table> nondim = heat ? heat->optional_table("nondimensional") : std::nullopt;
  const char* thermal_keys[] = {"conductivity", "heat_capacity", "thermal_expansion", "conductivity_law", "latent_heat",
                                "melting_temperature", "solidus", "liquidus", "conductivity_solid", "solid_treatment",
                                "viscosity_solid", "heat_capacity_solid"};

  // Phases, in file order.
  std::map<std::string, int> phase_index;
  std::vector<Table> phase_tables = root.array_of_tables("phase");
  for (Table ph : phase_tables) {
    PhaseConfig p;
    p.name = ph.string("name");
    {
      // The name heads columns of diagnostics.csv and the VTK files' per-phase arrays.
      bool plain = !p.name.empty() && p.name.size() <= 64;
      for (char ch : p.name)
        plain = plain && ((ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' ||
                          ch == '-' || ch == '.' || ch == '+');
      if (!plain)
        ph.fail("name", "'" + excerpt(p.name) + "': a phase name must be 1 to 64 letters, digits, '_', '-', '+' or '.' (it "
                        "names columns of diagnostics.csv, e.g. centroid_y_<name>)");
    }
    if (phase_index.count(p.name)) ph.fail("name", "phase '" + p.name + "' is defined twice");
    p.density = ph.real("density", {}, Range::positive());
    const bool dyn = ph.has("viscosity"), kin = ph.has("kinematic_viscosity");
    if (dyn && kin) ph.fail("kinematic_viscosity", "give either 'viscosity' (dynamic, Pa s) or 'kinematic_viscosity' (m^2/s), not both");
    if (nondim && (dyn || kin))
      ph.fail(dyn ? "viscosity" : "kinematic_viscosity",
              "is set by heat.nondimensional (Ra, Pr: paper eqs. 37-40, with a = 1, nu = Pr, beta = 1); remove it");
    if (nondim) p.viscosity = 0;  // set from Pr below (not written back: the stored case stays re-readable)
    else if (kin) p.viscosity = ph.real("kinematic_viscosity", {}, Range::non_negative()) * p.density;
    else if (!ph.has("viscosity_law")) p.viscosity = ph.real("viscosity", 0.0, Range::non_negative());
    if (ph.has("viscosity_law")) {
      // μ(T) piecewise linear through given points (physics/material/property_law_piecewise_linear.hpp).
      if (dyn || kin) ph.fail("viscosity_law", std::string("give either 'viscosity_law' or '") + (dyn ? "viscosity" : "kinematic_viscosity") + "', not both");
      if (!heat || nondim)
        ph.fail("viscosity_law", "is a viscosity that follows the temperature: it needs a [heat] table with dimensional "
                                 "properties (not heat.nondimensional)");
      Table law = ph.table("viscosity_law");
      read_piecewise_law(law, "viscosity", "mu(T)", "Pa s",
                         "a fluid particle of zero viscosity has no viscous time step", p.law_temperature, p.law_viscosity);
      // The largest value stands for the phase where one number is needed (the run-time estimate).
      p.viscosity = *std::max_element(p.law_viscosity.begin(), p.law_viscosity.end());
    }
    p.gamma = ph.real("gamma", 7.0, Range::at_least(1.0));
    if (heat && !nondim && ph.has("conductivity_law")) {
      // k(T) piecewise linear through given points (physics/heat/conductivity_law_piecewise_linear.hpp).
      if (ph.has("conductivity")) ph.fail("conductivity_law", "give either 'conductivity_law' or 'conductivity', not both");
      Table law = ph.table("conductivity_law");
      read_piecewise_law(law, "conductivity", "k(T)", "W/(m K)", "a particle of zero conductivity exchanges no heat",
                         p.k_law_temperature, p.k_law_conductivity);
      p.conductivity = *std::max_element(p.k_law_conductivity.begin(), p.k_law_conductivity.end());
    }
    if (heat && !nondim) {
      if (!p.conductivity_follows_temperature()) p.conductivity = ph.real("conductivity", {}, Range::non_negative());
      p.heat_capacity = ph.real("heat_capacity", {}, Range::positive());
      p.expansion = ph.real("thermal_expansion", 0.0);
      if (ph.has("latent_heat")) {
        // Melting and solidification by the enthalpy method (paper eqs. 47-50).
        p.latent_heat = ph.real("latent_heat", {}, Range::between(0.0, kLargest));
        if (!(p.latent_heat > 0)) ph.fail("latent_heat", "must be positive (remove the key for a material that does not change phase)");
        if (p.conductivity_follows_temperature())
          ph.fail("conductivity_law", "a material that changes phase takes 'conductivity' (liquid) and 'conductivity_solid', "
                                      "its conductivity by state; a conductivity_law beside them has not been made");
        if (ph.has("melting_temperature")) {
          for (const char* k : {"solidus", "liquidus"})
            if (ph.has(k)) ph.fail(k, "give either 'melting_temperature' (isothermal) or 'solidus' and 'liquidus', not both");
          p.solidus = p.liquidus = ph.real("melting_temperature", {}, Range::between(-kLargest, kLargest));
        } else {
          if (!ph.has("solidus") && !ph.has("liquidus"))
            ph.fail("latent_heat", "give the temperature of the phase change: 'melting_temperature' (isothermal) or "
                                   "'solidus' and 'liquidus' (a mushy range)");
          p.solidus = ph.real("solidus", {}, Range::between(-kLargest, kLargest));
          p.liquidus = ph.real("liquidus", {}, Range::between(-kLargest, kLargest));
          if (!(p.liquidus > p.solidus))
            ph.fail("liquidus", num(p.liquidus) + " K is not above the solidus " + num(p.solidus) +
                                    " K (an isothermal change: give 'melting_temperature')");
        }
        p.conductivity_solid = ph.real("conductivity_solid", p.conductivity, Range::between(0.0, kLargest));
        p.heat_capacity_solid = ph.real("heat_capacity_solid", p.heat_capacity, Range::positive());
        if (!(p.conductivity > 0) && !(p.conductivity_solid > 0))
          ph.fail("conductivity", "a material that melts and solidifies takes and gives its latent heat by conduction: its "
                                  "conductivity and conductivity_solid are both 0");
        // The solid in a flow: a viscous pseudo-fluid (physics/material/viscosity_pseudo_fluid_solid.hpp).
        if (heat->boolean("conduction_only", false)) {
          for (const char* k : {"solid_treatment", "viscosity_solid"})
            if (ph.has(k)) ph.fail(k, "a conduction-only case (heat.conduction_only = true) has no flow: remove it");
        } else {
          if (!ph.has("solid_treatment"))
            ph.fail("latent_heat", "a material that melts in a flow needs 'solid_treatment' (how its solid moves): "
                                   "\"pseudo_fluid\" (a viscous liquid of viscosity_solid) or \"frozen\" (particles held in place as walls), "
                                   "or run with heat.conduction_only = true");
          const std::string tr = ph.choice("solid_treatment", {"pseudo_fluid", "frozen"}, std::nullopt);
          if (tr == "frozen") {
            p.solid_treatment = PhaseConfig::SolidTreatment::Frozen;
            if (ph.has("viscosity_solid"))
              ph.fail("viscosity_solid", "is the solid's viscosity of solid_treatment = \"pseudo_fluid\"; a frozen solid does not "
                                         "flow: remove it");
          } else {
            p.solid_treatment = PhaseConfig::SolidTreatment::PseudoFluid;
          }
        }
        if (p.solid_is_pseudo_fluid()) {
          if (p.viscosity_follows_temperature())
            ph.fail("viscosity_law", "a material that melts takes 'viscosity' (liquid) and 'viscosity_solid', its viscosity "
                                     "by state; a viscosity_law beside them has not been made");
          if (!(p.viscosity > 0))
            ph.fail("viscosity", "the liquid of a pseudo-fluid solid needs a viscosity above 0 (its solid's rises from it)");
          p.viscosity_solid = ph.real("viscosity_solid", {}, Range::between(0.0, kLargest));
          if (!(p.viscosity_solid >= p.viscosity))
            ph.fail("viscosity_solid", num(p.viscosity_solid) + " Pa s is below the liquid's viscosity " + num(p.viscosity) +
                                           " Pa s: the pseudo-fluid solid is the more viscous one");
        }
      } else {
        for (const char* k : {"solid_treatment", "viscosity_solid"})
          if (ph.has(k)) ph.fail(k, "is used only with 'latent_heat' (a material that melts and solidifies)");
        for (const char* k : {"melting_temperature", "solidus", "liquidus", "conductivity_solid", "heat_capacity_solid"})
          if (ph.has(k)) ph.fail(k, "is used only with 'latent_heat' (a material that melts and solidifies)");
      }
    } else if (nondim) {
      for (const char* k : {"conductivity", "heat_capacity", "thermal_expansion", "viscosity", "kinematic_viscosity", "conductivity_law",
                            "latent_heat", "melting_temperature", "solidus", "liquidus", "conductivity_solid", "solid_treatment",
                            "viscosity_solid", "heat_capacity_solid"})
        if (ph.has(k))
          ph.fail(k, "is set by heat.nondimensional (Ra, Pr: paper eqs. 37-40, with a = 1, nu = Pr, beta = 1); remove it");
    } else {
      for (const char* k : thermal_keys)
        if (ph.has(k)) ph.fail(k, "is used only with heat transfer: add a [heat] table (docs/case-format.md)");
    }
    phase_index[p.name] = static_cast<int>(c.phases.size());
    c.phases.push_back(p);
  }
  // A misspelt [[phases]] entry would surface as an unknown phase name in a region: name it first.
  if (auto typo = root.unknown_table_like("phase"))
    root.fail("phase", "unknown table '" + *typo + " (misspelt?); did you mean [[phase]]?");
  if (c.phases.empty()) root.fail("phase", "at least one [[phase]] table is required");
  SPHASE_REQUIRE(c.phases.size() < 256, "too many phases");

  // Equation of state (not needed by a conduction-only case, whose particles do not move).
  const bool still = heat && heat->boolean("conduction_only", false);
  const bool has_eos = (!still && !c.projection_scheme()) || root.has("eos");
  Table eos = has_eos ? root.table("eos") : root;
  // A projection scheme has no sound speed; an [eos] table it is given (a WCSPH case run with
  // --set scheme.name=...) may stay, and its background pressure is used.
  c.sound_speed = has_eos ? eos.real("sound_speed", {}, Range::positive()) : (c.projection_scheme() ? 0.0 : 1.0);
  int densest = 0;
  for (std::size_t i = 0; i < c.phases.size(); ++i)
    if (c.phases[i].density > c.phases[densest].density) densest = static_cast<int>(i);
  std::vector<std::string> names;
  for (const auto& p : c.phases) names.push_back(p.name);
  if (has_eos) {
    c.reference_phase = phase_index.at(eos.choice("reference_phase", names, c.phases[densest].name));
    c.background_pressure = eos.real("background_pressure", 0.0, Range::non_negative());
  } else {
    c.reference_phase = densest;
  }

  // Interfaces between phases.
  if (auto itf = root.optional_table("interface")) {
    c.interface_sharpness = itf->real("sharpness", 0.0, Range::between(0.0, kLargest));
    if (c.interface_sharpness > 0 && c.phases.size() < 2)
      itf->fail("sharpness", "the interface-sharpness force acts between phases: the case defines only one phase");
    // Not validated with a projection scheme: the paper's bubble with isph_gps and eps = 0.01 is
    // unstable within 8 steps (docs/validation.md).
    if (c.interface_sharpness > 0 && c.projection_scheme())
      itf->fail("sharpness", "the interface-sharpness force has not been validated with the projection schemes (the paper's "
                             "bubble with scheme.name = \"isph_gps\" goes unstable within 8 steps): remove it or use scheme.name = \"wcsph\"");
    c.sharpness_model = itf->choice("sharpness_model", {"grenier2009", "das_das2009"}, std::string("grenier2009")) == "grenier2009"
                            ? SimulationConfig::SharpnessModel::Grenier2009
                            : SimulationConfig::SharpnessModel::DasDas2009;
    read_surface_tension(*itf, c, names, phase_index);
  }

  // Body force.
  std::optional<Table> body_force = root.optional_table("body_force");
  if (auto& bf = body_force) {
    c.gravity = bf->reals("gravity", n, std::vector<double>(n, 0.0));
    c.gravity_ramp_time = bf->real("ramp_time", 0.0, Range::non_negative());
    const std::string start = bf->choice("initial_pressure", {"auto", "uniform", "hydrostatic", "equilibrium"}, "auto");
    if ((start == "hydrostatic" || start == "equilibrium") && c.gravity_ramp_time > 0)
      bf->fail("initial_pressure", "initial_pressure = \"" + start + "\" starts with the full gravity: set ramp_time = 0");
    c.equilibrium_start = start == "equilibrium";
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

  read_heat(c, root, dom, heat, nondim, body_force, phase_tables);
  // Tested with the weakly compressible scheme only (tests/unit/test_viscosity_law.cpp,
  // test_surface_tension.cpp): refused with the projection schemes until a test runs them.
  if (c.projection_scheme()) {
    for (std::size_t k = 0; k < c.phases.size(); ++k)
      for (const char* key : {"viscosity_law", "conductivity_law"})
        if (phase_tables[k].has(key))
          phase_tables[k].fail(key, "a property that follows the temperature has been validated with scheme.name = \"wcsph\" "
                                    "only; the projection schemes are not tested with it");
    std::size_t pairs = 0;
    for (const auto& st : c.surface_tension) pairs += st.coefficient > 0;
    if (pairs > 1)
      root.fail("scheme", "surface tension of more than one phase pair has been validated with scheme.name = \"wcsph\" only; "
                          "the projection schemes are not tested with it");
  }
  // Melting in a flow is tested with the weakly compressible scheme (tests/unit/test_melting.cpp).
  for (std::size_t k = 0; k < c.phases.size(); ++k)
    if (c.phases[k].changes_phase() && !c.heat.conduction_only && c.projection_scheme())
      phase_tables[k].fail("latent_heat", "melting in a flow has been validated with scheme.name = \"wcsph\" only; the "
                                          "projection schemes are not tested with it (or run with heat.conduction_only = true)");
  // Buoyancy beside melting in a flow: no test runs it yet (the frozen particles' pressure takes
  // the plain weight, not the Boussinesq factor).
  for (std::size_t k = 0; k < c.phases.size(); ++k)
    if (c.phases[k].changes_phase() && !c.heat.conduction_only && c.heat.buoyancy != HeatConfig::Buoyancy::None)
      heat->fail("buoyancy", "buoyancy beside a material that melts in a flow (" + phase_tables[k].path() +
                                 ".latent_heat) has not been validated yet: remove heat.buoyancy or the latent heat");
  // Frozen particles: tested with one phase and number-density summation, without shifting.
  for (std::size_t k = 0; k < c.phases.size(); ++k) {
    if (!c.phases[k].solid_freezes() || c.heat.conduction_only) continue;
    if (c.phases.size() > 1)
      phase_tables[k].fail("solid_treatment", "\"frozen\" has been validated in cases of one phase only (the frozen particles' "
                                              "pressure is extrapolated from all their fluid neighbours): use \"pseudo_fluid\"");
    if (c.density != DensityMethod::Summation)
      phase_tables[k].fail("solid_treatment", "\"frozen\" needs particles.density = \"summation\" (its pass runs over the "
                                              "density pass's pairs)");
    if (c.shifting != ShiftingKind::None)
      phase_tables[k].fail("solid_treatment", "\"frozen\" is not combined with particles.shifting (a shift would move the "
                                              "frozen particles): remove the shifting");
  }
  if (c.equilibrium_start) {
    // Tested with the weakly compressible scheme, isothermal or with heat but no buoyancy.
    if (c.projection_scheme())
      body_force->fail("initial_pressure", "initial_pressure = \"equilibrium\" sets the initial density of the weakly compressible "
                                           "scheme; the projection schemes start at rho0: use \"auto\"");
    if (c.heat.enabled && c.heat.buoyancy != HeatConfig::Buoyancy::None)
      body_force->fail("initial_pressure", "initial_pressure = \"equilibrium\" is not available with heat.buoyancy (the weight "
                                           "of a heated fluid): use \"hydrostatic\"");
    int axes = 0;
    for (double gd : c.gravity) axes += gd != 0;
    if (axes > 1) body_force->fail("initial_pressure", "initial_pressure = \"equilibrium\" needs gravity along one coordinate axis, or none");
  }

  // Boiling and condensation (engine/schemes/boiling.hpp): one liquid-vapour pair.
  if (auto bt = root.optional_table("boiling")) {
    BoilingConfig& b = c.boiling;
    b.enabled = true;
    if (c.phases.size() < 2) bt->fail("liquid", "boiling needs a liquid and a vapour phase: the case defines only one phase");
    b.liquid = phase_index.at(bt->choice("liquid", names, std::nullopt));
    b.vapour = phase_index.at(bt->choice("vapour", names, std::nullopt));
    if (b.liquid == b.vapour) bt->fail("vapour", "must name another phase than 'liquid'");
    b.saturation_temperature = bt->real("saturation_temperature", {}, Range::between(-kLargest, kLargest));
    b.latent_heat = bt->real("latent_heat", {}, Range::between(0.0, kLargest));
    if (!(b.latent_heat > 0)) bt->fail("latent_heat", "the enthalpy of vaporisation must be positive");
    b.model = bt->choice("model", {"pushing", "mass_conserving"}, std::string("pushing")) == "pushing" ? BoilingConfig::Model::Pushing
                                                                                                      : BoilingConfig::Model::MassConserving;
    b.transfer = bt->choice("mass_transfer", {"saturated_interface", "conductance"}, std::string("saturated_interface")) == "conductance"
                     ? BoilingConfig::Transfer::Conductance
                     : BoilingConfig::Transfer::Saturated;
    const std::vector<double> band = bt->reals("interface_band", 2, std::vector<double>{0.0, 0.85});
    if (!(band[0] >= 0 && band[0] < band[1] && band[1] <= 1))
      bt->fail("interface_band", "give [c_min, c_max] with 0 <= c_min < c_max <= 1 (the smoothed colour of the liquid particles "
                                 "at the interface; the first liquid row of a plane interface has 0.69 at h = 2 dx, 0.75 at 1.5 dx)");
    b.band_min = band[0];
    b.band_max = band[1];
    b.creation_distance = bt->real("creation_distance", 1.5, {0.5, 4.0, false, false});
    const double lattice_volume = std::pow(c.dx, c.dim);
    const double m_vapour = c.phases[b.vapour].density * lattice_volume, m_liquid = c.phases[b.liquid].density * lattice_volume;
    b.vapour_particle_mass = bt->real("vapour_particle_mass", 0.0, Range::non_negative());  // 0: the vapour's lattice mass
    if (!(std::max(b.vapour_particle_mass, m_vapour) < 0.5 * m_liquid))
      bt->fail("vapour_particle_mass", num(b.vapour_particle_mass) + " kg is not below half the liquid particle's mass " + num(m_liquid) +
                                           " kg (rho_liquid dx^D): the vapour must be the lighter phase");
    if (b.model == BoilingConfig::Model::MassConserving)
      b.merge_fraction = bt->real("merge_fraction", 0.5, {0.0, 1.0, true, true});
    else if (bt->has("merge_fraction"))
      bt->fail("merge_fraction", "is used only with model = \"mass_conserving\" (with \"pushing\" the liquid keeps its mass)");
    if (!c.heat.enabled || c.heat.conduction_only)
      bt->fail("liquid", "boiling needs heat transfer in a flow: add a [heat] table (without conduction_only)");
    if (c.projection_scheme())
      bt->fail("liquid", "boiling has been validated with scheme.name = \"wcsph\" only; the projection schemes are not tested with it");
    if (c.density != DensityMethod::Summation)
      bt->fail("liquid", "boiling needs particles.density = \"summation\" (its interface pass runs over the density pass's pairs)");
    if (c.shifting != ShiftingKind::None)
      bt->fail("liquid", "boiling is not combined with particles.shifting yet: remove the shifting");
    for (int q : {b.liquid, b.vapour})
      if (c.phases[q].changes_phase() || c.phases[q].viscosity_follows_temperature() || c.phases[q].conductivity_follows_temperature())
        phase_tables[q].fail(c.phases[q].changes_phase() ? "latent_heat" : c.phases[q].viscosity_follows_temperature() ? "viscosity_law" : "conductivity_law",
                             "a phase that boils or condenses (boiling." + std::string(q == b.liquid ? "liquid" : "vapour") +
                                 ") has constant properties: melting and temperature laws are not combined with boiling yet");
    if (c.heat.buoyancy != HeatConfig::Buoyancy::None)
      heat->fail("buoyancy", "thermal buoyancy beside boiling has not been validated yet: remove heat.buoyancy (the weight of the "
                             "phases acts through their densities)");
    // Tested (tests/unit/test_boiling.cpp, validate stefan_evaporation) with the liquid and its
    // vapour alone and without the interface forces.
    if (c.phases.size() > 2)
      bt->fail("liquid", "boiling has been validated with two phases, the liquid and its vapour; the case defines " +
                             std::to_string(c.phases.size()));
    if (c.has_surface_tension())
      root.fail("interface", "surface tension beside boiling has not been validated yet: remove the [[interface.surface_tension]] table");
    if (c.interface_sharpness > 0)
      root.fail("interface", "the interface-sharpness force beside boiling has not been validated yet: remove interface.sharpness");
    if (c.viscous_term == ViscousTerm::FullStress)
      part.fail("viscous_term", "\"full_stress\" beside boiling has not been validated yet: use \"hu_adams2006\"");
  }

  // The difference form of the pressure term (physics/pressure/pressure_difference_monaghan1992.hpp).
  // With several phases it is the density-weighted term's difference form
  // (physics/pressure/pressure_density_weighted_adami2012.hpp).
  if (c.pressure_term == PressureTerm::Difference) {
    if (c.phases.size() > 1 && c.shifting != ShiftingKind::Fickian)
      part.fail("pressure_term", "\"difference\" exerts no force on the particles' disorder: with several phases it needs "
                                 "particle shifting (particles.shifting = \"fickian\")");
    if (c.projection_scheme())
      part.fail("pressure_term", "\"difference\" is a term of the weakly compressible scheme (scheme.name = \"wcsph\"); the "
                                 "projection schemes take \"hu_adams2006\" or \"density_weighted\"");
    // Validated with several phases on isothermal flows without the sharpness force (docs/validation.md).
    if (c.phases.size() > 1 && c.heat.enabled && c.heat.buoyancy != HeatConfig::Buoyancy::None)
      part.fail("pressure_term", "\"difference\" with several phases has not been validated with thermal buoyancy "
                                 "(heat.buoyancy): use \"density_weighted\" or \"hu_adams2006\"");
    if (c.phases.size() > 1 && c.interface_sharpness > 0)
      part.fail("pressure_term", "\"difference\" with several phases has not been validated with the interface-sharpness "
                                 "force (interface.sharpness): use \"density_weighted\" or \"hu_adams2006\"");
  }

  if (c.viscous_term == ViscousTerm::FullStress)
    for (const auto& p : c.phases)
      if (p.viscosity_follows_temperature())
        part.fail("viscous_term", "\"full_stress\" has not been made for viscosities that follow the temperature (phase '" +
                                      p.name + "' has a viscosity_law): use \"hu_adams2006\"");
  if (c.viscous_term == ViscousTerm::FullStress && c.phases.size() < 2)
    part.fail("viscous_term", "\"full_stress\" adds the viscous stress at the jump of viscosity between phases: the case defines "
                              "only one phase (remove the key)");

  if (c.shifting == ShiftingKind::Fickian) {
    if (c.projection_scheme())
      part.fail("shifting", "particle shifting is a part of the weakly compressible scheme (scheme.name = \"wcsph\"); the "
                            "projection schemes have their own position correction (scheme.density_correction)");
    if (c.heat.enabled && c.heat.conduction_only)
      part.fail("shifting", "a conduction-only case (heat.conduction_only = true) keeps its particles still: remove the key");
    for (int d = 0; d < c.dim; ++d)
      for (int side = 0; side < 2; ++side)
        if (c.boundary[d][side] == BoundaryKind::Open)
          part.fail("shifting", std::string("domain.boundary.") + axis_name(d) + (side ? "_max" : "_min") +
                                    " is open, which makes a free surface; particle shifting would push the particles "
                                    "out through it (a free surface is not supported with shifting yet)");
  }

  // Regions.
  const auto lattice = lattice_size(c, part, has_spacing);
  LatticeColumns cols;
  for (int d = 0; d < c.dim; ++d)
    for (long i = 0; i < lattice.n[static_cast<std::size_t>(d)]; ++i)
      cols.axis[static_cast<std::size_t>(d)].push_back(c.domain_min[d] + (static_cast<double>(i) + 0.5) * c.dx);
  for (Table r : root.array_of_tables("region")) c.regions.push_back(read_region(r, c.dim, phase_index, false, cols, c.heat.enabled));
  if (c.regions.empty()) root.fail("region", "at least one [[region]] table is required to place fluid");

  // Time.
  Table time = root.table("time");
  c.t_end = time.real("end", {}, Range::positive());
  c.cfl = time.real("cfl", 0.25, {0.0, 1.0, true, false});
  c.viscous_factor = time.real("viscous_factor", 0.125, {0.0, 1.0, true, false});
  // The projection schemes need a shorter body-force step: at 0.25 a tank of ν = 0.0024 at rest
  // blew up within 43 steps near its bottom wall, at 0.1 it stayed at rest (|u| < 3e-6, measured).
  c.force_factor = time.real("force_factor", c.projection_scheme() ? 0.1 : 0.25, {0.0, 1.0, true, false});
  if (c.heat.enabled) c.thermal_factor = time.real("thermal_factor", 0.125, {0.0, 1.0, true, false});
  else if (time.has("thermal_factor")) time.fail("thermal_factor", "is used only with heat transfer: add a [heat] table");
  c.steady_tolerance = time.real("steady_tolerance", 0.0, Range::between(0.0, 1.0));
  // The window may stay in a case whose test is switched off (--set time.steady_tolerance=0).
  if (c.steady_tolerance > 0 || time.has("steady_window")) c.steady_window = time.real("steady_window", {}, Range::positive());
  if (c.steady_tolerance > 0 && c.heat.enabled && c.heat.conduction_only)
    time.fail("steady_tolerance", "tests the kinetic energy for a steady state; a conduction-only case has no flow: remove the key");
  // The test compares the means of the last three windows.
  if (c.steady_tolerance > 0 && 3 * c.steady_window > c.t_end)
    time.fail("steady_window", num(c.steady_window) + " s: the steady-state test compares the last three windows, which "
                               "time.end = " + num(c.t_end) + " s cannot hold; use at most time.end / 3");
  c.dt_max = time.real("max_dt", 0.0, Range::non_negative());
  c.max_steps = static_cast<long>(time.integer("max_steps", 0, Range::non_negative()));
  c.damping_until = time.real("damping_until", 0.0, Range::non_negative());
  c.damping_rate = time.real("damping_rate", 0.0, Range::non_negative());

  // Output.
  std::optional<Table> out = root.optional_table("output");
  if (out) {
    c.output_interval = out->real("interval", c.t_end / 50, Range::positive());
    c.output_fields = out->strings("fields", c.output_fields, fluid_output_field_names());
    if (!c.heat.enabled)
      for (const char* f : {"temperature", "enthalpy", "heating_rate"})
        if (std::find(c.output_fields.begin(), c.output_fields.end(), f) != c.output_fields.end())
          out->fail("fields", std::string("'") + f + "' is written only with heat transfer: add a [heat] table");
    auto listed = [&](const char* f) { return std::find(c.output_fields.begin(), c.output_fields.end(), f) != c.output_fields.end(); };
    if (!c.has_surface_tension())
      for (const char* f : {"colour", "interface_normal", "unit_normal", "curvature"})
        if (listed(f))
          out->fail("fields", std::string("'") + f + "' is computed only with surface tension" +
                                  (c.surface_tension.empty() ? " (add an [[interface.surface_tension]] table)" : " (its coefficient is 0)") +
                                  ": remove it from the list");
    if (listed("gauge_potential") && c.scheme != SchemeKind::ProjectionGps)
      out->fail("fields", "'gauge_potential' is computed only by scheme.name = \"isph_gps\": remove it from the list");
    bool variable_mu = false;
    for (const auto& p : c.phases) variable_mu = variable_mu || p.viscosity_follows_temperature() || p.solid_is_pseudo_fluid();
    bool variable_k = false, melts = false;
    for (const auto& p : c.phases) {
      variable_k = variable_k || p.conductivity_follows_temperature() || p.changes_phase();
      melts = melts || p.changes_phase();
    }
    bool freezes = false;
    for (const auto& p : c.phases) freezes = freezes || (p.solid_freezes() && !c.heat.conduction_only);
    if (listed("frozen") && !freezes)
      out->fail("fields", "'frozen' is a field only where a phase's solid is held as frozen particles (phase.solid_treatment = "
                          "\"frozen\"): remove it from the list");
    for (const char* k : {"evaporated_mass", "interface_conductance", "vapour_normal"})
      if (listed(k) && !c.boiling.enabled)
        out->fail("fields", std::string("'") + k + "' is a field only in a case that boils (a [boiling] table): remove it from the list");
    if (listed("liquid_fraction") && !melts)
      out->fail("fields", "'liquid_fraction' is a field only where a phase melts (phase.latent_heat): remove it from the list");
    if (listed("conductivity") && !variable_k)
      out->fail("fields", "'conductivity' is a field only where a phase's conductivity follows the temperature or its "
                          "state (phase.conductivity_law, phase.latent_heat): remove it from the list");
    if (listed("viscosity") && !variable_mu)
      out->fail("fields", "'viscosity' is a field only where a phase's viscosity follows the temperature or its state (phase.viscosity_law, phase.solid_treatment = \"pseudo_fluid\"): "
                          "remove it from the list");
    if (listed("density_rate") && c.density != DensityMethod::Continuity)
      out->fail("fields", "'density_rate' is computed only with particles.density = \"continuity\": remove it from the list");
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
  check_heat_magnitudes(c, heat, nondim, phase_tables);
  check_magnitudes(c, root, dom, eos, phase_tables, body_force);
  check_wall_temperatures(c);
  check_run_length(c, time, out, part, phase_tables, body_force, has_spacing);
  check_memory(c, lattice, part, has_spacing);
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
  namespace fs = std::filesystem;
  if (name.empty()) throw Error("the case name is empty; give a case file or a built-in case (see 'sphase cases')");
  const fs::path p(name);
  std::error_code ec;
  const auto st = fs::status(p, ec);
  if (fs::is_regular_file(st)) return p;
  if (fs::is_directory(st)) throw Error("'" + excerpt(name, 100) + "' is a folder; give the path of a .toml case file");
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
    throw Error("case file '" + excerpt(name, 100) + "': " + ec.message());
  if (fs::exists(st)) throw Error("case file '" + excerpt(name, 100) + "' is not a regular file");
  fs::path b = builtin_cases_dir() / name;
  if (b.extension() != ".toml") b += ".toml";
  if (fs::is_regular_file(b, ec)) return b;
  throw Error("no case file '" + excerpt(name, 100) + "' and no built-in case of that name (see 'sphase cases')");
}

}  // namespace sphase::io
