#include "sphase/cases/lattice_fill.hpp"

#include <cmath>
#include <functional>
#include <sstream>

#include "sphase/cases/expression.hpp"
#include "sphase/core/error.hpp"
#include "sphase/core/text.hpp"
#include "sphase/core/stop_signal.hpp"

namespace sphase::cases {

namespace {

template <int D>
std::vector<std::string> coordinate_names() {
  return D == 2 ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"x", "y", "z"};
}

template <int D>
double evaluate_at(const Expression& e, const Vec<D>& x) {
  std::array<double, D> at{};
  for (int d = 0; d < D; ++d) at[d] = x[d];
  return e(std::span<const double>(at.data(), at.size()));
}

// A region with its surface expression compiled once.
template <int D>
struct CompiledRegion {
  const RegionConfig* region;
  std::optional<Expression> height;
  std::optional<Expression> surface;      // Inside: the level-set function
  std::optional<Expression> temperature;  // initial temperature here, if the region gives one
  std::vector<Expression> velocity;       // initial velocity here, per axis, if the region gives one
  std::vector<CompiledRegion> parts;

  explicit CompiledRegion(const RegionConfig& r) : region(&r) {
    if (!r.temperature.empty()) temperature = Expression::parse(r.temperature, coordinate_names<D>());
    for (const auto& v : r.velocity) velocity.push_back(Expression::parse(v, coordinate_names<D>()));
    if (r.shape == RegionConfig::Shape::Below || r.shape == RegionConfig::Shape::Above) {
      std::vector<std::string> vars{"x"};
      if (D == 3) vars.push_back("y");
      height = Expression::parse(r.height, vars);
    }
    if (r.shape == RegionConfig::Shape::Inside) surface = Expression::parse(r.surface, coordinate_names<D>());
    for (const auto& p : r.parts) parts.emplace_back(p);
  }

  bool contains(const Vec<D>& x) const {
    const RegionConfig& r = *region;
    switch (r.shape) {
      case RegionConfig::Shape::Box:
        for (int d = 0; d < D; ++d)
          if (x[d] < r.min[d] || x[d] > r.max[d]) return false;
        return true;
      case RegionConfig::Shape::Ball: {
        Real s = 0;
        for (int d = 0; d < D; ++d) s += (x[d] - r.centre[d]) * (x[d] - r.centre[d]);
        return s <= r.radius * r.radius;
      }
      case RegionConfig::Shape::Below:
      case RegionConfig::Shape::Above: {
        std::array<double, 2> args{x[0], D == 3 ? x[1] : 0.0};
        const double f = (*height)(std::span<const double>(args.data(), D - 1));
        return r.shape == RegionConfig::Shape::Below ? x[D - 1] < f : x[D - 1] > f;
      }
      case RegionConfig::Shape::Inside:
        return evaluate_at(*surface, x) <= 0;
      case RegionConfig::Shape::Union:
        for (const auto& p : parts)
          if (p.contains(x)) return true;
        return false;
    }
    return false;
  }
};

// Visits every point; a Ctrl-C or SIGTERM stops the visit within a few milliseconds.
template <int D>
void for_each_lattice_point(const std::array<long, D>& lo, const std::array<long, D>& hi,
                            const std::function<void(const std::array<long, D>&)>& f) {
  std::array<long, D> i = lo;
  std::uint32_t visited = 0;
  while (true) {
    if ((++visited & 0xffffu) == 0 && stop_requested())
      throw InterruptedError("interrupted while building the particles; nothing was written");
    f(i);
    int d = 0;
    while (d < D) {
      if (++i[d] < hi[d]) break;
      i[d] = lo[d];
      ++d;
    }
    if (d == D) return;
  }
}

}  // namespace

template <int D>
std::array<long, D> lattice_counts(const SimulationConfig& cfg) {
  std::array<long, D> n{};
  for (int d = 0; d < D; ++d) {
    const Real cells = (cfg.domain_max[d] - cfg.domain_min[d]) / cfg.dx;
    n[d] = std::lround(cells);
    SPHASE_REQUIRE(n[d] >= 1 && std::abs(cells - n[d]) < 1e-6 * std::max(1.0, cells),
                   "domain length along axis " << d << " (" << cfg.domain_max[d] - cfg.domain_min[d]
                   << ") is not a whole number of particle spacings (dx = " << cfg.dx << ")");
  }
  // Particle indices are 32-bit: refuse lattices with more points, before allocating anything.
  double points = 1;
  for (int d = 0; d < D; ++d) points *= static_cast<double>(n[d]);
  SPHASE_REQUIRE(points < 4.0e9, "the domain holds " << points << " lattice points at dx = " << cfg.dx
                                     << " (particles.resolution); sphase indexes at most 4e9 particles");
  return n;
}

template <int D>
FluidLattice<D> fill_fluid(const SimulationConfig& cfg) {
  const auto n = lattice_counts<D>(cfg);
  std::vector<CompiledRegion<D>> regions;
  for (const auto& r : cfg.regions) regions.emplace_back(r);
  FluidLattice<D> out;
  const bool heat = cfg.heat.enabled;
  const std::optional<Expression> t0 =
      heat ? std::optional<Expression>(Expression::parse(cfg.heat.initial_temperature, coordinate_names<D>())) : std::nullopt;
  for_each_lattice_point<D>(std::array<long, D>{}, n, [&](const std::array<long, D>& i) {
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = cfg.domain_min[d] + (i[d] + 0.5) * cfg.dx;
    int phase = -1;
    const Expression* temperature = heat ? &*t0 : nullptr;
    const std::string* where = &cfg.heat.initial_temperature_where;
    const std::string* text = &cfg.heat.initial_temperature;
    const CompiledRegion<D>* moving = nullptr;  // the last region containing x: its velocity, if it gives one
    for (const auto& r : regions)
      if (r.contains(x)) {
        phase = r.region->phase;
        moving = &r;
        if (r.temperature) {
          temperature = &*r.temperature;
          where = &r.region->temperature_where;
          text = &r.region->temperature;
        }
      }
    if (phase >= 0) {
      out.x.push_back(x);
      out.phase.push_back(phase);
      Vec<D> u{};
      if (moving && !moving->velocity.empty())
        for (int d = 0; d < D; ++d) {
          u[d] = evaluate_at<D>(moving->velocity[static_cast<std::size_t>(d)], x);
          if (!(std::abs(u[d]) <= 1e100)) {
            std::ostringstream os;
            os << moving->region->velocity_where << ": component " << d + 1 << ", '" << excerpt(moving->region->velocity[static_cast<std::size_t>(d)])
               << "', is " << u[d] << " at the particle x = " << x[0];
            for (int a = 1; a < D; ++a) os << ", " << "xyz"[a] << " = " << x[a];
            os << "; the initial velocity must be finite (within 1e100) on every particle of the region";
            throw Error(os.str());
          }
        }
      out.velocity.push_back(u);
      if (heat) {
        const double t = evaluate_at<D>(*temperature, x);
        if (!(std::abs(t) <= 1e100)) {
          std::ostringstream os;
          os << *where << ": expression '" << excerpt(*text) << "' is ";
          if (std::isfinite(t)) os << t << ", beyond 1e100 K,";
          else os << (std::isnan(t) ? "nan" : "inf");
          os << " at the particle x = " << x[0];
          for (int d = 1; d < D; ++d) os << ", " << "xyz"[d] << " = " << x[d];
          os << "; the initial temperature must be finite (within 1e100) on every particle it applies to";
          throw Error(os.str());
        }
        out.temperature.push_back(t);
      }
    }
  });
  return out;
}

template <int D>
std::size_t count_fluid(const SimulationConfig& cfg) {
  const auto n = lattice_counts<D>(cfg);
  std::vector<CompiledRegion<D>> regions;
  for (const auto& r : cfg.regions) regions.emplace_back(r);
  std::size_t count = 0;
  for_each_lattice_point<D>(std::array<long, D>{}, n, [&](const std::array<long, D>& i) {
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = cfg.domain_min[d] + (i[d] + 0.5) * cfg.dx;
    for (const auto& r : regions)
      if (r.contains(x)) {
        ++count;
        return;
      }
  });
  return count;
}

// Layer k (k = 0, 1, ...) lies (k + ½) dx outside the wall surface, so it is within the support 2h
// of a fluid particle inside the domain only if (k + ½) dx < 2h: ceil(2h/dx − ½) layers.
int wall_layer_count(const SimulationConfig& cfg) {
  return static_cast<int>(std::ceil(cfg.support() / cfg.dx - 0.5 - 1e-9));
}

template <int D>
WallLattice<D> fill_walls(const SimulationConfig& cfg) {
  const auto n = lattice_counts<D>(cfg);
  const long layers = wall_layer_count(cfg);
  auto is_wall = [](BoundaryKind k) { return k == BoundaryKind::NoSlip || k == BoundaryKind::FreeSlip; };
  std::array<long, D> lo{}, hi{};
  for (int d = 0; d < D; ++d) {
    lo[d] = is_wall(cfg.boundary[d][0]) ? -layers : 0;
    hi[d] = n[d] + (is_wall(cfg.boundary[d][1]) ? layers : 0);
  }
  WallLattice<D> out;
  for_each_lattice_point<D>(lo, hi, [&](const std::array<long, D>& i) {
    bool outside = false, no_slip = false;
    int thermal_side = -1, thermal_rank = -1;
    for (int d = 0; d < D; ++d) {
      const int side = i[d] < 0 ? 0 : (i[d] >= n[d] ? 1 : -1);
      if (side < 0) continue;
      outside = true;
      if (cfg.boundary[d][side] == BoundaryKind::NoSlip) no_slip = true;
      const auto kind = cfg.heat.walls[d][side].kind;
      const int rank = kind == ThermalWallConfig::Kind::Temperature ? 2 : (kind == ThermalWallConfig::Kind::HeatFlux ? 1 : 0);
      if (rank > thermal_rank) { thermal_rank = rank; thermal_side = 2 * d + side; }
    }
    if (!outside) return;
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = cfg.domain_min[d] + (i[d] + 0.5) * cfg.dx;
    out.x.push_back(x);
    out.no_slip.push_back(no_slip ? 1 : 0);
    out.thermal_side.push_back(thermal_side);
  });
  return out;
}

#define SPHASE_INSTANTIATE(D)                                                        \
  template std::array<long, D> lattice_counts<D>(const SimulationConfig&);           \
  template FluidLattice<D> fill_fluid<D>(const SimulationConfig&);                   \
  template std::size_t count_fluid<D>(const SimulationConfig&);                      \
  template WallLattice<D> fill_walls<D>(const SimulationConfig&);
SPHASE_INSTANTIATE(2)
SPHASE_INSTANTIATE(3)
#undef SPHASE_INSTANTIATE

}  // namespace sphase::cases
