#include "sphase/validation_cases/validations.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <numeric>

#include "sphase/cases/expression.hpp"
#include "sphase/diagnostics/interface_contour.hpp"
#include "sphase/diagnostics/sph_sample.hpp"
#include "sphase/diagnostics/wall_heat_flux.hpp"
#include "sphase/engine/dispatch.hpp"
#include "sphase/run/runner.hpp"
#include "sphase/io/atomic_file.hpp"
#include "sphase/io/case_config.hpp"
#include "sphase/validation_cases/check.hpp"
#include "sphase/validation_cases/mass_by_id.hpp"
#include "sphase/validation_cases/stefan_reference.hpp"
#include "sphase/validation_cases/surface_tension.hpp"
#include "sphase/validation_cases/tables.hpp"

namespace sphase::validation {

namespace {

namespace fs = std::filesystem;

struct Context {
  std::string name;
  fs::path output;
  std::vector<std::string> sets;
};

using Body = std::function<std::vector<Check>(Context&)>;

struct Validation {
  std::string name, description;
  Body body;
};

io::LoadedCase load(const std::string& case_name, const Context& ctx) {
  return io::load_case(io::resolve_case(case_name), ctx.sets);
}

void write_meta(const fs::path& dir, const std::string& stem, const std::map<std::string, std::string>& kv) {
  io::write_file_atomic(dir / (stem + "_meta.csv"), [&](std::ostream& os) {
    os << "key,value\n";
    for (const auto& [k, v] : kv) os << k << ",\"" << v << "\"\n";
  });
}

void plot(const std::string& script, const fs::path& dir) {
  const fs::path py = fs::path(SPHASE_SOURCE_DIR) / "validation" / "plots" / (script + ".py");
  const std::string cmd = std::string(SPHASE_PYTHON) + " \"" + py.string() + "\" \"" + dir.string() + "\"";
  if (std::system(cmd.c_str()) != 0)
    std::fprintf(stderr, "sphase: warning: plotting failed (%s)\n", cmd.c_str());
  else
    std::printf("sphase: plot written to %s\n", (dir / (script + ".png")).string().c_str());
}

template <int D, class K>
RunResult run_solver(CaseSolver<D, K>& s, const Context& ctx, const io::LoadedCase& lc,
                     const typename Runner<D, K>::Observer& obs = {}) {
  RunOptions opt{ctx.output, false, true, lc.resolved_toml};
  Runner<D, K> runner(s, opt);
  return runner.run(obs);
}

// Rows of particles binned by their vertical coordinate: mean of (coordinate, value) per bin.
template <int D>
std::vector<std::pair<double, double>> binned(const FluidSet<D>& f, int axis, double lo, double width, int nbins,
                                              const std::function<bool(std::size_t)>& use,
                                              const std::function<double(std::size_t)>& value) {
  std::vector<double> sy(nbins, 0), sv(nbins, 0), n(nbins, 0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!use(i)) continue;
    const int b = static_cast<int>(std::floor((f.x[i][axis] - lo) / width));
    if (b < 0 || b >= nbins) continue;
    sy[b] += f.x[i][axis];
    sv[b] += value(i);
    n[b] += 1;
  }
  std::vector<std::pair<double, double>> out;
  for (int b = 0; b < nbins; ++b)
    if (n[b] > 0) out.emplace_back(sy[b] / n[b], sv[b] / n[b]);
  return out;
}

// Sums over rows of height dx of the particles for which use(i): coordinate, pressure, its
// square, mass and count, row b = floor((x_up − lo) / dx) clamped to [0, nb).
struct RowSums {
  std::vector<double> y, p, p2, m, n;
  double mean_p(int b) const { return p[b] / n[b]; }
  double std_p(int b) const { return std::sqrt(std::max(0.0, p2[b] / n[b] - mean_p(b) * mean_p(b))); }
};
template <int D>
RowSums row_sums(const FluidSet<D>& f, int up, double lo, double dx, int nb, const std::function<bool(std::size_t)>& use) {
  RowSums r{std::vector<double>(nb, 0), std::vector<double>(nb, 0), std::vector<double>(nb, 0), std::vector<double>(nb, 0),
            std::vector<double>(nb, 0)};
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!use(i)) continue;
    const int b = std::clamp(static_cast<int>(std::floor((f.x[i][up] - lo) / dx)), 0, nb - 1);
    r.y[b] += f.x[i][up]; r.p[b] += f.p[i]; r.p2[b] += f.p[i] * f.p[i]; r.m[b] += f.mass[i]; r.n[b] += 1;
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// 1. Hydrostatic tanks.
// Pressure profile: liquid particles binned in rows of height dx; the mean pressure of each row is
// compared with the weight of the liquid above it, p_ref(y) = p_top + |g| m_above(y) / A (A the
// horizontal area, m_above the mass of the rows above plus half of the row's own), which holds
// whatever the liquid's compression. p_top is the background pressure (free surface, a) or the
// mean gas pressure (b). Rows closer than 3h to the surface/interface are excluded (kernel
// truncation). Error of a row: |p − p_ref| / (p_ref − p_top); the check is the largest over rows.
template <int D, class K>
std::vector<Check> hydrostatic(Context& ctx, const io::LoadedCase& lc, bool two_phase) {
  const SimulationConfig& cfg = lc.config;
  CaseSolver<D, K> s(cfg, cases::fill_fluid<D>(cfg), cases::fill_walls<D>(cfg));
  const std::size_t n = s.fluid().size();
  std::vector<double> max_speed_series;
  run_solver(s, ctx, lc, [&](const CaseSolver<D, K>& sv) {
    double vmax = 0;
    for (std::size_t i = 0; i < sv.fluid().size(); ++i) vmax = std::max(vmax, norm(sv.fluid().v[i]));
    max_speed_series.push_back(vmax);
  });
  const auto& f = s.fluid();
  const int up = D - 1;
  const double g = std::abs(cfg.gravity[up]);
  double area = 1;
  for (int d = 0; d < D - 1; ++d) area *= cfg.domain_max[d] - cfg.domain_min[d];
  // Surface / interface height from the liquid's volume: Σ V_liquid / A.
  double vol_l = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (f.phase[i] == 0) vol_l += f.vol[i];
  const double y_top = cfg.domain_min[up] + vol_l / area;
  double p_top = cfg.background_pressure;
  if (two_phase) {
    double sp = 0, cnt = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (f.phase[i] == 1 && f.x[i][up] > y_top + 3 * s.kernel().h) { sp += f.p[i]; cnt += 1; }
    p_top = sp / cnt;
  }
  const double exclude = 3 * s.kernel().h;
  const int nb = static_cast<int>(std::ceil((y_top - cfg.domain_min[up]) / cfg.dx)) + 2;
  const RowSums rows = row_sums(f, up, cfg.domain_min[up], cfg.dx, nb, [&](std::size_t i) { return f.phase[i] == 0; });
  // Noise (reported): the largest standard deviation of p within a row, over ρ g H.
  const double rho_g_depth = g * cfg.phases[0].density * (y_top - cfg.domain_min[up]);
  double worst = 0, mass_above = 0, noise = 0;
  std::vector<std::vector<double>> prof;
  bool top_row = true;
  for (int b = nb - 1; b >= 0; --b) {
    if (rows.n[b] == 0) continue;
    const double y = rows.y[b] / rows.n[b], p = rows.mean_p(b);
    const double head = g * (mass_above + 0.5 * rows.m[b]) / area;
    // A projection scheme fixes no pressure level in a closed tank (it sets the minimum to the
    // background pressure): the reference takes its level from the top row.
    if (top_row && cfg.projection_scheme() && !two_phase) p_top = p - head;
    top_row = false;
    mass_above += rows.m[b];
    prof.push_back({y, p, p_top + head});
    if (y_top - y < exclude) continue;
    worst = std::max(worst, std::abs(p - p_top - head) / head);
    noise = std::max(noise, rows.std_p(b) / rho_g_depth);
  }
  std::printf("%s reported row_pressure_noise=%.3g (largest standard deviation of p in a row over rho g H), steps %ld\n",
              cfg.name.c_str(), noise, static_cast<long>(s.steps()));
  write_csv(ctx.output / "profile.csv", "coord,measured,reference", prof);
  write_meta(ctx.output, "profile", {{"title", cfg.name + ": pressure at t=" + std::to_string(s.time())},
                                     {"xlabel", "height y"}, {"ylabel", "pressure p"}});
  plot("profile", ctx.output);

  // Escapes: fluid outside the tank's walls (open sides excluded).
  long escaped = 0, crossed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < D; ++d) {
      const bool lo_wall = cfg.boundary[d][0] != BoundaryKind::Open, hi_wall = cfg.boundary[d][1] != BoundaryKind::Open;
      if ((lo_wall && f.x[i][d] < cfg.domain_min[d]) || (hi_wall && f.x[i][d] > cfg.domain_max[d])) { ++escaped; break; }
    }
    // Interface crossing: a liquid particle more than one spacing above the interface or a gas
    // particle more than one spacing below it.
    if (two_phase && ((f.phase[i] == 0 && f.x[i][up] > y_top + cfg.dx) || (f.phase[i] == 1 && f.x[i][up] < y_top - cfg.dx)))
      ++crossed;
  }
  const double u_scale = std::sqrt(g * (y_top - cfg.domain_min[up]));
  std::vector<Check> checks{
      {"max_row_pressure_error_rel_hydrostatic", worst, 0.0, 0.01, false},
      {"final_max_speed_over_sqrt_gH", max_speed_series.back() / u_scale, 0.0, 0.01, false},
      {"particles_outside_tank", double(escaped), 0.0, 0.0, false},
  };
  if (two_phase) checks.push_back({"particles_across_interface", double(crossed), 0.0, 0.0, false});
  return checks;
}

// The closed tank with each incompressibility scheme: WCSPH and the projections (PPS, PPS with
// the density correction, GPS, GPS with the density correction). Per scheme: the largest row
// error of the mean pressure against the weight above (as above), the pressure noise (the
// largest standard deviation of p within a row, over ρ g H), the final largest speed over
// sqrt(g H), and the Poisson solves' iterations. Rows within 3h of the top are compared too
// (a closed tank has no surface), the bottom rows included.
template <int D, class K>
std::vector<Check> hydrostatic_schemes(Context& ctx, const io::LoadedCase&) {
  struct Variant { const char* name; const char* scheme; const char* correction; };
  const Variant variants[] = {{"wcsph", "wcsph", nullptr},
                              {"isph_pps", "isph_pps", "false"},
                              {"isph_pps_dc", "isph_pps", "true"},
                              {"isph_gps", "isph_gps", "false"},
                              {"isph_gps_dc", "isph_gps", "true"}};
  std::vector<Check> checks;
  std::vector<std::vector<double>> table;
  for (std::size_t v = 0; v < std::size(variants); ++v) {
    // Each variant is the case loaded with its [scheme] keys set, so that it gets the scheme's
    // own defaults (io/case_config.cpp) and its checkpoints name the scheme that wrote them.
    Context sub{ctx.name, ctx.output / variants[v].name, ctx.sets};
    sub.sets.push_back(std::string("scheme.name=") + variants[v].scheme);
    if (variants[v].correction) sub.sets.push_back(std::string("scheme.density_correction=") + variants[v].correction);
    const auto lc = load("hydrostatic_tank", sub);
    const SimulationConfig& cfg = lc.config;
    fs::create_directories(sub.output);
    CaseSolver<D, K> s(cfg, cases::fill_fluid<D>(cfg), cases::fill_walls<D>(cfg));
    const int up = D - 1;
    const double g = std::abs(cfg.gravity[up]);
    const double H = cfg.domain_max[up] - cfg.domain_min[up];
    double final_speed = std::numeric_limits<double>::quiet_NaN();
    std::string failure;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      run_solver(s, sub, lc, [&](const CaseSolver<D, K>&) {});
      final_speed = 0;
      for (std::size_t i = 0; i < s.fluid().size(); ++i) final_speed = std::max(final_speed, norm(s.fluid().v[i]));
    } catch (const InstabilityError& e) {
      failure = e.what();
      std::printf("sphase: %s: %s\n", variants[v].name, e.what());
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto& f = s.fluid();
    double area = 1;
    for (int d = 0; d < D - 1; ++d) area *= cfg.domain_max[d] - cfg.domain_min[d];
    const int nb = static_cast<int>(std::llround(H / cfg.dx));
    const RowSums rows = row_sums(f, up, cfg.domain_min[up], cfg.dx, nb, [](std::size_t) { return true; });
    // The pressure level is free in a closed tank: the reference takes the top row's mean.
    double mass_above = 0, worst = 0, noise = 0, p_top = 0;
    bool first = true;
    std::vector<std::vector<double>> prof;
    for (int b = nb - 1; b >= 0; --b) {
      if (rows.n[b] == 0) continue;
      const double head = g * (mass_above + 0.5 * rows.m[b]) / area;
      mass_above += rows.m[b];
      const double p = rows.mean_p(b);
      if (first) { p_top = p - head; first = false; }
      const double ref = p_top + head;
      prof.push_back({rows.y[b] / rows.n[b], p, ref});
      worst = std::max(worst, std::abs(p - ref) / (g * cfg.phases[0].density * H));
      noise = std::max(noise, rows.std_p(b) / (g * cfg.phases[0].density * H));
    }
    write_csv(sub.output / "profile.csv", "coord,measured,reference", prof);
    write_meta(sub.output, "profile", {{"title", cfg.name + " (" + variants[v].name + "): pressure at t=" + std::to_string(s.time())},
                                       {"xlabel", "height y"}, {"ylabel", "pressure p"}});
    plot("profile", sub.output);
    const ProjectionStats* st = s.projection_stats();
    const double iters = st && st->solves > 0 ? double(st->iterations) / double(st->solves) : 0;
    const double solve_s = st ? st->setup_seconds + st->solve_seconds + st->assemble_seconds : 0;
    std::printf("sphase: %-12s t=%.3g steps=%ld wall=%.2f s (Poisson: %ld solves, %.1f iterations each, %.2f s, max residual %.2g) "
                "row error %.3g noise %.3g max speed %.3g\n",
                variants[v].name, s.time(), s.steps(), wall, st ? st->solves : 0L, iters, solve_s, st ? st->max_residual : 0.0,
                worst, noise, final_speed / std::sqrt(g * H));
    table.push_back({double(v), s.time(), double(s.steps()), wall, worst, noise, final_speed / std::sqrt(g * H), iters, solve_s});
    const std::string n = variants[v].name;
    checks.push_back({n + "_max_row_pressure_error_over_rho_g_H", failure.empty() ? worst : std::nan(""), 0.0, 0.01, false});
    checks.push_back({n + "_final_max_speed_over_sqrt_gH", failure.empty() ? final_speed / std::sqrt(g * H) : std::nan(""), 0.0, 0.01, false});
  }
  write_csv(ctx.output / "schemes.csv",
            "variant(0 wcsph 1 pps 2 pps_dc 3 gps 4 gps_dc),time,steps,wall_s,max_row_error,max_row_noise,final_max_speed,"
            "iterations_per_solve,poisson_seconds",
            table);
  return checks;
}

// ---------------------------------------------------------------------------------------------
// 2. Poiseuille flow. u(y, t) = g/(2ν) y (L − y)
//   − Σ_n 4 g L² / (ν π³ (2n+1)³) sin(π y (2n+1)/L) exp(−(2n+1)² π² ν t / L²)  (Morris et al. 1997).
double poiseuille_exact(double y, double t, double g, double nu, double L) {
  double u = g / (2 * nu) * y * (L - y);
  for (int n = 0; n < 200; ++n) {
    const double k = 2 * n + 1;
    u -= 4 * g * L * L / (nu * pi * pi * pi * k * k * k) * std::sin(pi * y * k / L) * std::exp(-k * k * pi * pi * nu * t / (L * L));
  }
  return u;
}

template <int D, class K>
std::vector<Check> poiseuille(Context& ctx, const io::LoadedCase& lc) {
  const SimulationConfig& cfg = lc.config;
  const double L = cfg.domain_max[1] - cfg.domain_min[1];
  const double g = cfg.gravity[0];
  const double nu = cfg.phases[0].viscosity / cfg.phases[0].density;
  const double umax = g * L * L / (8 * nu);
  const double tau = L * L / (pi * pi * nu);           // slowest decay time of the transient
  const double t_early = 0.25 * tau;
  CaseSolver<D, K> s(cfg, cases::fill_fluid<D>(cfg), cases::fill_walls<D>(cfg));
  const int nb = static_cast<int>(std::lround(L / cfg.dx));
  std::vector<std::vector<double>> prof;
  double err_early = -1, t_early_seen = 0;
  auto profile_error = [&](const CaseSolver<D, K>& sv, double t, const std::string& label_time) {
    const auto rows = binned<D>(sv.fluid(), 1, cfg.domain_min[1], cfg.dx, nb, [](std::size_t) { return true; },
                                [&](std::size_t i) { return sv.fluid().v[i][0]; });
    double worst = 0;
    for (const auto& [y, u] : rows) {
      const double ue = poiseuille_exact(y - cfg.domain_min[1], t, g, nu, L);
      worst = std::max(worst, std::abs(u - ue) / umax);
      prof.push_back({y, u, ue, std::stod(label_time)});
    }
    return worst;
  };
  run_solver(s, ctx, lc, [&](const CaseSolver<D, K>& sv) {
    if (err_early < 0 && sv.time() >= t_early - 1e-12) {
      t_early_seen = sv.time();
      err_early = profile_error(sv, sv.time(), std::to_string(sv.time()));
    }
  });
  const double err_final = profile_error(s, s.time(), std::to_string(s.time()));
  io::write_file_atomic(ctx.output / "profile.csv", [&](std::ostream& os) {
    os << "coord,measured,reference,label\n";
    for (const auto& r : prof) os << r[0] << ',' << r[1] << ',' << r[2] << ",t=" << r[3] << '\n';
  });
  write_meta(ctx.output, "profile", {{"title", cfg.name + ": velocity profile"},
                                     {"xlabel", "y"}, {"ylabel", "u_x"}});
  plot("profile", ctx.output);
  std::printf("%s: transient profile compared at t=%.4g (%.2f decay times, first output after %.2f), steady at t=%.4g (%.1f decay times)\n",
              ctx.name.c_str(), t_early_seen, t_early_seen / tau, t_early / tau, s.time(), s.time() / tau);
  return {{"max_profile_error_over_umax_steady", err_final, 0.0, 0.01, false},
          {"max_profile_error_over_umax_transient", err_early, 0.0, 0.01, false}};
}

// ---------------------------------------------------------------------------------------------
// 3. Rayleigh–Taylor: mass, and the colour-0.5 contour against Grenier et al. (2009).
std::vector<Vec<2>> read_reference_contour(int t) {
  const fs::path file = fs::path(SPHASE_SOURCE_DIR) / "validation" / "reference" /
                        ("grenier2009_rt_interface_t" + std::to_string(t) + ".csv");
  std::ifstream in(file);
  SPHASE_REQUIRE(in, "cannot read reference " << file.string());
  std::vector<Vec<2>> pts;
  std::string line;
  while (std::getline(in, line)) {
    double x, y;
    if (std::sscanf(line.c_str(), "%lf,%lf", &x, &y) == 2) pts.push_back(Vec<2>{{x, y}});
  }
  return pts;
}

template <int D, class K>
std::vector<Check> rayleigh_taylor(Context& ctx, const io::LoadedCase& lc) {
  if constexpr (D != 2) {
    throw Error("the Rayleigh-Taylor validation is 2-D");
  } else {
    const SimulationConfig& cfg = lc.config;
    CaseSolver<2, K> s(cfg, cases::fill_fluid<2>(cfg), cases::fill_walls<2>(cfg));
    const double mass0 = total_mass_by_id(s.fluid());
    const int heavy = 1;
    std::map<int, std::pair<double, double>> dist;  // t -> (mean, max) in dx
    // Tips of the colour-0.5 contour: the heavy spike's lowest and the light bubble's highest
    // point, ours and the reference's.
    struct Tips { double spike, bubble, spike_ref, bubble_ref; };
    std::map<int, Tips> tips;
    long outside = 0;  // fluid particles beyond the walls, summed over the snapshots
    auto y_range = [](const auto& points) {
      double lo = 1e300, hi = -1e300;
      for (const auto& p : points) { lo = std::min(lo, p[1]); hi = std::max(hi, p[1]); }
      return std::pair{lo, hi};
    };
    run_solver(s, ctx, lc, [&](const CaseSolver<2, K>& sv) {
      const int t = static_cast<int>(std::lround(sv.time()));
      if (std::abs(sv.time() - t) > 1e-9 || (t != 1 && t != 3 && t != 5)) return;
      const auto segs = colour_contour(sv.fluid(), sv.fluid_cells(), sv.kernel(), heavy, sv.box(), 0.5 * cfg.dx);
      const auto ref = read_reference_contour(t);
      double sum = 0, mx = 0;
      for (const auto& p : ref) {
        const double d = distance_to_segments(p, segs) / cfg.dx;
        sum += d;
        mx = std::max(mx, d);
      }
      dist[t] = {sum / ref.size(), mx};
      std::vector<Vec<2>> ours;
      for (const auto& sg : segs) { ours.push_back(sg.a); ours.push_back(sg.b); }
      const auto [s_lo, s_hi] = y_range(ours);
      const auto [r_lo, r_hi] = y_range(ref);
      tips[t] = {s_lo, s_hi, r_lo, r_hi};
      for (std::size_t i = 0; i < sv.fluid().size(); ++i) {
        const auto& xi = sv.fluid().x[i];
        if (xi[0] < cfg.domain_min[0] || xi[0] > cfg.domain_max[0] || xi[1] < cfg.domain_min[1] || xi[1] > cfg.domain_max[1])
          ++outside;
      }
      std::vector<std::vector<double>> parts, cont;
      for (std::size_t i = 0; i < sv.fluid().size(); ++i)
        parts.push_back({sv.fluid().x[i][0], sv.fluid().x[i][1], double(sv.fluid().phase[i])});
      for (const auto& sg : segs) cont.push_back({sg.a[0], sg.a[1], sg.b[0], sg.b[1]});
      write_csv(ctx.output / ("particles_t" + std::to_string(t) + ".csv"), "x,y,phase", parts);
      write_csv(ctx.output / ("contour_t" + std::to_string(t) + ".csv"), "x0,y0,x1,y1", cont);
    });
    const double mass1 = total_mass_by_id(s.fluid());
    std::vector<std::vector<double>> metrics;
    for (const auto& [t, d] : dist)
      metrics.push_back({double(t), d.first, d.second, tips[t].spike, tips[t].bubble, tips[t].spike_ref, tips[t].bubble_ref});
    write_csv(ctx.output / "metrics.csv",
              "time,mean_distance_dx,max_distance_dx,spike_tip_y,bubble_tip_y,reference_spike_tip_y,reference_bubble_tip_y", metrics);
    plot("rayleigh_taylor", ctx.output);
    std::vector<Check> checks{{"relative_mass_change", std::abs(mass1 - mass0) / mass0, 0.0, 0.0, false},
                              {"particles_outside_walls_t1_t3_t5", double(outside), 0.0, 0.0, false}};
    // Distances from the reference contour to ours, in particle spacings. Tolerances: the mean
    // within 2 spacings at t = 1 and 3 (shape captured), within 4 at t = 5 (rolled-up tails).
    for (const auto& [t, d] : dist) {
      const double tol_mean = t == 5 ? 4.0 : 2.0;
      checks.push_back({"interface_mean_distance_dx_t" + std::to_string(t), d.first, 0.0, tol_mean, false});
      checks.push_back({"interface_max_distance_dx_t" + std::to_string(t), d.second, 0.0, 5 * tol_mean, false});
    }
    // Tip heights against the reference's, within the same number of spacings as the mean
    // distance (2 at t = 1 and 3, 4 at t = 5).
    for (const auto& [t, tp] : tips) {
      const double tol = (t == 5 ? 4.0 : 2.0) * cfg.dx;
      checks.push_back({"spike_tip_y_t" + std::to_string(t), tp.spike, tp.spike_ref, tol, false});
      checks.push_back({"bubble_tip_y_t" + std::to_string(t), tp.bubble, tp.bubble_ref, tol, false});
    }
    if (dist.size() != 3) checks.push_back({"snapshots_t1_t3_t5", double(dist.size()), 3.0, 0.0, false});
    return checks;
  }
}

// ---------------------------------------------------------------------------------------------
// 3b. Rayleigh–Taylor early growth against linear theory, σ = √(A g k + ν²k⁴) − νk²,
// A = (ρ_heavy − ρ_light)/(ρ_heavy + ρ_light), k = 2π/λ. The case's interface amplitude is
// replaced by a small one (0.02, ka = 0.13); the amplitude a(t) = (max − min)/2 of the
// colour-0.5 contour's height over the interior is fitted to the linear solution of the
// initial-value problem from rest, a(t) = a(0) cosh(σ t), up to t = 1.2 (ka < 0.25).
template <int D, class K>
std::vector<Check> rayleigh_taylor_growth(Context& ctx, io::LoadedCase lc) {
  if constexpr (D != 2) {
    throw Error("the Rayleigh-Taylor growth validation is 2-D");
  } else {
    // The small-amplitude mode sin(k x) of the periodic case (cases/rayleigh_taylor_linear.toml)
    // against the exact linear theory of two viscous fluids between no-slip walls, for an
    // interface released from rest: eta(t)/eta0 = F(t), tabulated by
    // validation/rayleigh_taylor_linear_theory.py --table (the reference file's parameters must
    // be the case's). F is not a pure exponential (it approaches 0.548 exp(s t) only for s t > 3):
    // the measured amplitude is fitted by C F(lambda t) over the outputs where |a| <= 0.05 (k a <=
    // 0.31, linear), C and lambda free, and the measured growth rate is lambda s. The amplitude
    // is the mode's Fourier coefficient of the light phase's area,
    //   a(t) = -(2/L) sum_{light} V_b sin(k (x_b - x_min)),
    // the interface displacement for a single-valued interface (an integral over particles: no
    // contour and no noise of its extremes).
    const SimulationConfig& cfg = lc.config;
    SPHASE_REQUIRE(cfg.phases.size() == 2 && cfg.regions.size() == 2, "expects the rayleigh_taylor_linear case (two phases, two regions)");
    SPHASE_REQUIRE(cfg.boundary[0][0] == BoundaryKind::Periodic, "expects periodic sides (the sin(k x) mode is an eigenmode of a periodic box only)");
    const fs::path ref_file = fs::path(SPHASE_SOURCE_DIR) / "validation" / "reference" / "rayleigh_taylor_linear_theory.csv";
    std::vector<std::string> table;
    std::map<std::string, double> par = read_reference_parameters(ref_file, &table);
    std::vector<double> ft, ff;
    for (const std::string& line : table)
      if (line[0] != 't') {  // past the header t,amplitude_ratio
        const auto comma = line.find(',');
        ft.push_back(std::stod(line.substr(0, comma)));
        ff.push_back(std::stod(line.substr(comma + 1)));
      }
    const double L = cfg.domain_max[0] - cfg.domain_min[0];
    const double k = 2 * pi / L;
    const double rho_l = cfg.phases[0].density, rho_h = cfg.phases[1].density;
    const double nu = cfg.phases[0].viscosity / rho_l;
    const double g = std::abs(cfg.gravity[1]);
    const double y_mid = 0.5 * (cfg.domain_min[1] + cfg.domain_max[1]);
    auto same = [](double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(b)); };
    SPHASE_REQUIRE(same(par["rho_heavy"], rho_h) && same(par["rho_light"], rho_l) && same(par["nu"], nu) &&
                       same(par["nu"], cfg.phases[1].viscosity / rho_h) && same(par["g"], g) && same(par["k"], k) &&
                       same(par["h_up"], cfg.domain_max[1] - y_mid) && same(par["h_low"], y_mid - cfg.domain_min[1]) &&
                       par["sigma"] == 0 && !cfg.has_surface_tension(),
                   "the case's fluids or box are not those of " << ref_file.filename().string()
                       << ": regenerate it with validation/rayleigh_taylor_linear_theory.py --table");
    const double s_theory = par["s"];
    SPHASE_REQUIRE(ft.size() > 2 && cfg.t_end * 1.3 < ft.back(), "the reference table ends before the run (t = " << ft.back() << ")");
    CaseSolver<2, K> s(cfg, cases::fill_fluid<2>(cfg), cases::fill_walls<2>(cfg));
    std::vector<std::vector<double>> series;
    RunOptions opt{ctx.output, false, true, lc.resolved_toml};
    Runner<2, K> runner(s, opt);
    const int light = 0;
    const RunResult rr = runner.run([&](const CaseSolver<2, K>& sv) {
      const auto& f = sv.fluid();
      double sum = 0;
      for (std::size_t i = 0; i < f.size(); ++i)
        if (f.phase[i] == light) sum += f.vol[i] * std::sin(k * (f.x[i][0] - cfg.domain_min[0]));
      series.push_back({sv.time(), -2 * sum / L});
    });
    auto F = [&](double t) { return interpolate(ft, ff, t); };
    const double a_linear = 0.05;
    std::vector<std::array<double, 2>> fit;  // (t, log |a|) of the linear range
    for (const auto& r : series)
      if (r[0] > 0 && std::abs(r[1]) <= a_linear && r[1] != 0) fit.push_back({r[0], std::log(std::abs(r[1]))});
    SPHASE_REQUIRE(fit.size() >= 10, "only " << fit.size() << " outputs in the linear range |a| <= " << a_linear);
    double best = std::numeric_limits<double>::infinity(), lambda = 1, offset = 0;
    for (double lam = 0.5; lam <= 1.5; lam += 1e-4) {
      double c = 0;
      for (const auto& p : fit) c += p[1] - std::log(F(lam * p[0]));
      c /= static_cast<double>(fit.size());
      double e = 0;
      for (const auto& p : fit) { const double d = p[1] - std::log(F(lam * p[0])) - c; e += d * d; }
      if (e < best) { best = e; lambda = lam; offset = c; }
    }
    const double s_measured = lambda * s_theory;
    std::vector<std::vector<double>> rows, ref;
    for (const auto& r : series) {
      rows.push_back({r[0], std::abs(r[1])});
      ref.push_back({r[0], std::exp(offset) * F(r[0])});
    }
    write_csv(ctx.output / "series.csv", "t,amplitude", rows);
    write_csv(ctx.output / "series_reference.csv", "t,amplitude", ref);
    write_meta(ctx.output, "series", {{"title", "Rayleigh-Taylor mode amplitude: sphase vs exact linear theory (release from rest)"},
                                      {"log_y", "1"}});
    plot("timeseries", ctx.output);
    std::printf("%s: %zu fluid particles (dx = %.5g), %ld steps, %.3g s; exact linear theory s = %.4f (walls at y = %g, %g; "
                "the approximation sqrt(A g k + nu^2 k^4) - nu k^2 = %.4f); fit of C F(lambda t) over t in (0, %.3g] "
                "(|a| <= %.2g, %zu outputs): lambda = %.4f, C = %.4f (a(0) = %.5f), rms misfit of log a %.4f\n",
                ctx.name.c_str(), rr.fluid_particles, cfg.dx, rr.steps, rr.wall_seconds, s_theory, cfg.domain_min[1],
                cfg.domain_max[1],
                std::sqrt((rho_h - rho_l) / (rho_h + rho_l) * g * k + nu * nu * k * k * k * k) - nu * k * k,
                fit.back()[0], a_linear, fit.size(), lambda, std::exp(offset), series.front()[1],
                std::sqrt(best / static_cast<double>(fit.size())));
    return {{"growth_rate_s", s_measured, s_theory, 0.03, true}};
  }
}

// ---------------------------------------------------------------------------------------------
// 4. 3-D smoke: a few steps run, stay finite and conserve mass.
template <int D, class K>
std::vector<Check> smoke(Context& ctx, const io::LoadedCase& lc) {
  CaseSolver<D, K> s(lc.config, cases::fill_fluid<D>(lc.config), cases::fill_walls<D>(lc.config));
  const double m0 = total_mass_by_id(s.fluid());
  const RunResult r = run_solver(s, ctx, lc);
  const double m1 = total_mass_by_id(s.fluid());
  std::printf("%s: %zu fluid + %zu wall particles, %ld steps, %.3g fluid particle-steps/s\n", ctx.name.c_str(),
              r.fluid_particles, r.wall_particles, r.steps, r.particle_steps_per_second);
  return {{"reached_end_time", s.time(), lc.config.t_end, 1e-9, true},
          {"relative_mass_change", std::abs(m1 - m0) / m0, 0.0, 0.0, false},
          {"steps_run_at_least_10", double(r.steps >= 10), 1.0, 0.0, false}};
}

// ---------------------------------------------------------------------------------------------
// 5. Heat conduction in slabs (paper eqs. 35-36, Figs. 4-5): two bodies at T^l and T^r brought
// into contact at x = 0.5, the outer sides held at T^l and T^r. The semi-infinite solution
// (Carslaw & Jaeger 1965) holds while the diffusion length 2 sqrt(a t) is short of the sides:
//   x < 0.5: T = T^l + T^c erfc((0.5 - x) / (2 sqrt(a_l t)))
//   x > 0.5: T = T^l + T^c [1 + (k_l/k_r) sqrt(a_r/a_l) erf((x - 0.5) / (2 sqrt(a_r t)))]
//   T^c = (k_r/sqrt(a_r)) / (k_r/sqrt(a_r) + k_l/sqrt(a_l)) (T^r - T^l),  a = k/(rho c).
// The semi-infinite solution is 2e-4 off the side temperatures at t = 10 (erfc(2.5)/2): below that
// the homogeneous slab is checked against the exact solution of the finite slab instead,
//   T = T^l + (T^r − T^l) [x + Σ_n 2 cos(nπ/2)/(nπ) sin(nπx) exp(−a n²π² t)],
// and its error against eqs. 35-36 is printed beside it.
// Errors over all particles at t = 10 for 25x25, 50x50 and 100x100 particles, and the observed
// order of the max and L2 errors between 50 and 100.
double slab_exact_finite(double x, double t, double a, double t_l, double t_r) {
  double sum = x;
  for (int n = 1; n < 100000; ++n) {
    const double decay = std::exp(-a * n * n * pi * pi * t);
    if (decay < 1e-18) break;
    sum += 2 * std::cos(n * pi / 2) / (n * pi) * std::sin(n * pi * x) * decay;
  }
  return t_l + (t_r - t_l) * sum;
}

double slab_exact(double x, double t, const PhaseConfig& l, const PhaseConfig& r, double t_l, double t_r) {
  const double al = l.conductivity / (l.density * l.heat_capacity), ar = r.conductivity / (r.density * r.heat_capacity);
  const double el = l.conductivity / std::sqrt(al), er = r.conductivity / std::sqrt(ar);
  const double tc = er / (er + el) * (t_r - t_l);
  if (x < 0.5) return t_l + tc * std::erfc((0.5 - x) / (2 * std::sqrt(al * t)));
  return t_l + tc * (1 + (l.conductivity / r.conductivity) * std::sqrt(ar / al) * std::erf((x - 0.5) / (2 * std::sqrt(ar * t))));
}

template <int D, class K>
std::vector<Check> heat_slab(Context& ctx, const io::LoadedCase&) {
  std::vector<Check> checks;
  std::vector<std::vector<double>> prof;
  std::vector<std::string> labels;
  std::vector<double> max_err, l2_err;
  const int resolutions[] = {25, 50, 100};
  for (int n : resolutions) {
    Context sub = ctx;
    sub.sets.push_back("particles.resolution=" + std::to_string(n));
    sub.output = ctx.output / ("n" + std::to_string(n));
    const auto lc = load(ctx.name, sub);
    const SimulationConfig& cfg = lc.config;
    SPHASE_REQUIRE(cfg.heat.enabled && cfg.heat.walls[0][0].kind == ThermalWallConfig::Kind::Temperature &&
                       cfg.heat.walls[0][1].kind == ThermalWallConfig::Kind::Temperature,
                   "the slab validation needs fixed temperatures on x_min and x_max");
    // The analytic solution needs constant side temperatures.
    auto constant = [](const std::string& text) {
      const auto e = cases::Expression::parse(text, {"x", "y", "t"});
      SPHASE_REQUIRE(e.is_constant(), "the slab validation needs constant temperatures on x_min and x_max, not '" << text << "'");
      return e({0.0, 0.0, 0.0});
    };
    const double t_l = constant(cfg.heat.walls[0][0].temperature), t_r = constant(cfg.heat.walls[0][1].temperature);
    const PhaseConfig& left = cfg.phases.front();
    const PhaseConfig& right = cfg.phases.back();
    CaseSolver<D, K> s(cfg, cases::fill_fluid<D>(cfg), cases::fill_walls<D>(cfg));
    fs::create_directories(sub.output);
    const RunResult r = run_solver(s, sub, lc);
    const auto& f = s.fluid();
    const bool homogeneous = left.conductivity == right.conductivity && left.density == right.density &&
                             left.heat_capacity == right.heat_capacity;
    const double a = left.conductivity / (left.density * left.heat_capacity);
    auto exact = [&](double x) {
      return homogeneous ? slab_exact_finite(x, s.time(), a, t_l, t_r) : slab_exact(x, s.time(), left, right, t_l, t_r);
    };
    double emax = 0, e2 = 0, emax_si = 0;
    Vec<D> at{};
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double e = f.T[i] - exact(f.x[i][0]);
      if (std::abs(e) > emax) at = f.x[i];
      emax = std::max(emax, std::abs(e));
      e2 += e * e;
      emax_si = std::max(emax_si, std::abs(f.T[i] - slab_exact(f.x[i][0], s.time(), left, right, t_l, t_r)));
      // The row nearest mid-height, for the plot.
      if (std::abs(f.x[i][1] - 0.5) < 0.5 * cfg.dx + 1e-12 && f.x[i][1] > 0.5)
        prof.push_back({f.x[i][0], f.T[i], n == 100 ? exact(f.x[i][0]) : NAN, double(n)});
    }
    const double l2 = std::sqrt(e2 / double(f.size()));
    max_err.push_back(emax);
    l2_err.push_back(l2);
    std::printf("%s %dx%d: max |T - T_exact| = %.4g at (%.4g, %.4g), L2 = %.4g at t = %g against the %s (max %.4g against "
                "eqs. 35-36) (%ld steps, %.3g fluid particle-steps/s)\n",
                ctx.name.c_str(), n, n, emax, at[0], at[1], l2, s.time(),
                homogeneous ? "finite-slab series" : "semi-infinite eqs. 35-36", emax_si, r.steps, r.particle_steps_per_second);
  }
  io::write_file_atomic(ctx.output / "profile.csv", [&](std::ostream& os) {
    os << "coord,measured,reference,label\n";
    char buf[128];
    for (const auto& row : prof) {
      std::snprintf(buf, sizeof buf, "%.10g,%.10g,%.10g,%dx%d\n", row[0], row[1], row[2], int(row[3]), int(row[3]));
      os << buf;
    }
  });
  write_meta(ctx.output, "profile", {{"title", ctx.name + ": T along y = 0.5 at t = 10 against the analytic solution"},
                                     {"xlabel", "x"}, {"ylabel", "temperature T"}});
  plot("profile", ctx.output);
  const double order_max = std::log2(max_err[1] / max_err[2]), order_l2 = std::log2(l2_err[1] / l2_err[2]);
  std::printf("%s observed order 50->100: max %.3g, L2 %.3g\n", ctx.name.c_str(), order_max, order_l2);
  checks.push_back({"max_error_50x50", max_err[1], 0.0, 1e-2, false});
  checks.push_back({"l2_error_50x50", l2_err[1], 0.0, 3e-3, false});
  // The error falls from 25 to 50, and at 100 stays below 1e-3: at a fixed h/dx the SPH
  // Laplacian keeps a relative error of a few 1e-3 on the lattice, which does not fall with
  // the spacing, and the homogeneous slab reaches it at 50 (6e-5, helped by a cancellation
  // with the time-step error) and 100 (2e-4). Where the 50x50 error is above that floor
  // (1e-3: the inhomogeneous slab) it must also fall from 50 to 100.
  checks.push_back({"max_error_falls_25_50", double(max_err[0] > max_err[1]), 1.0, 0.0, false});
  checks.push_back({"l2_error_falls_25_50", double(l2_err[0] > l2_err[1]), 1.0, 0.0, false});
  checks.push_back({"max_error_100x100", max_err[2], 0.0, 1e-3, false});
  if (max_err[1] > 1e-3) {
    checks.push_back({"max_error_falls_50_100", double(max_err[1] > max_err[2]), 1.0, 0.0, false});
    checks.push_back({"l2_error_falls_50_100", double(l2_err[1] > l2_err[2]), 1.0, 0.0, false});
  }
  return checks;
}

// ---------------------------------------------------------------------------------------------
// 5b. Vertical slot: fluid between a hot wall x = 0 and a cold wall x = L, periodic vertically,
// Boussinesq buoyancy about the mean temperature. Below the onset of its instability the steady
// state is conduction, T = T_h − ΔT x/L, with the exact parallel flow of the buoyancy–viscous
// balance ν v'' = −g β (T − T_ref):
//   v(x) = g β ΔT L² / (12 ν) ξ (1 − ξ)(1 − 2ξ),  ξ = x/L
// (max 0.0962 g β ΔT L²/(12 ν) at ξ = 0.211). It checks the buoyancy, viscous and no-slip
// terms together on a flow that shears the particles without end.
template <int D, class K>
std::vector<Check> vertical_slot(Context& ctx, const io::LoadedCase& lc) {
  const SimulationConfig& cfg = lc.config;
  SPHASE_REQUIRE(D == 2 && cfg.heat.enabled && cfg.phases.size() == 1 && cfg.heat.walls[0][0].temperature == "1" &&
                     cfg.heat.walls[0][1].temperature == "0" && cfg.heat.reference_temperature == 0.5 &&
                     cfg.boundary[1][0] == BoundaryKind::Periodic && cfg.gravity.size() == 2 && cfg.gravity[0] == 0,
                 "the slot validation needs a 2-D one-phase case, T = 1 on x_min and 0 on x_max, reference temperature 0.5, "
                 "periodic along y and gravity along y");
  const double L = cfg.domain_max[0] - cfg.domain_min[0];
  const auto& ph = cfg.phases[0];
  const double nu = ph.viscosity / ph.density;
  const double scale = -cfg.gravity[1] * ph.expansion * 1.0 * L * L / (12 * nu);  // ΔT = 1
  auto exact = [&](double x) {
    const double xi = (x - cfg.domain_min[0]) / L;
    return scale * xi * (1 - xi) * (1 - 2 * xi);
  };
  const double vmax = scale * 0.0962250448649376;  // max of ξ(1−ξ)(1−2ξ) = √3/18
  CaseSolver<D, K> s(cfg, cases::fill_fluid<D>(cfg), cases::fill_walls<D>(cfg));
  const RunResult r = run_solver(s, ctx, lc);
  const auto& f = s.fluid();
  const int nb = static_cast<int>(std::lround(L / cfg.dx));
  const auto rows = binned<D>(f, 0, cfg.domain_min[0], cfg.dx, nb, [](std::size_t) { return true; },
                              [&](std::size_t i) { return f.v[i][1]; });
  double worst = 0, num = 0, den = 0;
  for (const auto& [x, v] : rows) {
    worst = std::max(worst, std::abs(v - exact(x)) / vmax);
    num += v * exact(x);
    den += exact(x) * exact(x);
  }
  const double amplitude = num / den;  // least-squares ratio of the profile to the exact one
  // Temperature: least-squares slope over the particles; transverse speed (the particles' noise).
  double sx = 0, st = 0, sxx = 0, sxt = 0, u2 = 0;
  const double n = static_cast<double>(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) {
    sx += f.x[i][0]; st += f.T[i]; sxx += f.x[i][0] * f.x[i][0]; sxt += f.x[i][0] * f.T[i];
    u2 += f.v[i][0] * f.v[i][0];
  }
  const double slope = (n * sxt - sx * st) / (n * sxx - sx * sx) * L;  // per ΔT/L
  io::write_file_atomic(ctx.output / "profile.csv", [&](std::ostream& os) {
    os << "coord,measured,reference,label\n";
    for (const auto& [x, v] : rows) os << x << ',' << v << ',' << exact(x) << ",t=" << s.time() << '\n';
  });
  write_meta(ctx.output, "profile", {{"title", cfg.name + ": vertical velocity across the slot"}, {"xlabel", "x"}, {"ylabel", "v"}});
  plot("profile", ctx.output);
  std::printf("%s: t = %.4g after %ld steps, %.3g s, %.3g fluid particle-steps/s: v amplitude %.4f of the exact profile "
              "(max %.4g), largest bin error %.3f %% of v_max; temperature slope %.4f (exact -1); rms transverse speed "
              "%.3g (%.2f %% of v_max)\n",
              ctx.name.c_str(), s.time(), r.steps, r.wall_seconds, r.particle_steps_per_second, amplitude, vmax, 100 * worst,
              slope, std::sqrt(u2 / n), 100 * std::sqrt(u2 / n) / vmax);
  return {{"velocity_amplitude", amplitude, 1.0, 0.02, false},
          {"max_profile_error_over_vmax", worst, 0.0, 0.03, false},
          {"temperature_slope", -slope, 1.0, 0.01, false}};
}

// A number as %g prints it (titles of plots).
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

// Melting and solidification (paper eqs. 47-50). The front of a slab is the
// liquid share of its mass times its length (docs/heat-transfer.md: with number-density
// summation the particles' mass is 0.5 % below ρ0 dx², which a division by the width carries).
//
// The Stefan problems (cases/stefan_one_phase.toml, stefan_two_phase.toml): a slab along x of a
// material at T_m (one-phase) or subcooled to T_i and held there at x_max (two-phase), melted
// from x_min held at T_w, conduction only, isothermal (the solid's own k_s and c_s in the
// two-phase problem, k_s = k_l in the one-phase); against Neumann's solution
// (validation_cases/stefan_reference.hpp) at each output time: the front (targets 2 % one-phase,
// 3 % two-phase) and the temperatures of the particles wholly liquid (and, two-phase, wholly
// solid, x <= 0.6 L: the held far side differs from the semi-infinite solid there by 2 % of
// T_m − T_i at t = 0.08) against the superheat (one-phase: 1 % from t = 0.02, the first output
// at t = 0.01 reported beside it; two-phase 2 %).
template <int D, class K>
std::vector<Check> stefan(Context& ctx, const io::LoadedCase& lc) {
  const SimulationConfig& cfg = lc.config;
  SPHASE_REQUIRE(D == 2 && cfg.phases.size() == 1 && cfg.heat.enabled && cfg.heat.conduction_only && cfg.phases[0].changes_phase() &&
                     cfg.phases[0].solidus == cfg.phases[0].liquidus && cfg.phases[0].conductivity_solid > 0 &&
                     cfg.heat.walls[0][0].kind == ThermalWallConfig::Kind::Temperature,
                 "the Stefan validation needs a 2-D conduction-only slab of one phase that melts isothermally, with a conducting "
                 "solid and x_min at a fixed temperature");
  const PhaseConfig& ph = cfg.phases[0];
  const double t_w = std::stod(cfg.heat.walls[0][0].temperature), t_m = ph.solidus, t_i = std::stod(cfg.heat.initial_temperature);
  const bool two_phase = t_i < t_m;
  SPHASE_REQUIRE(t_w > t_m && t_i <= t_m && (!two_phase || (cfg.heat.walls[0][1].kind == ThermalWallConfig::Kind::Temperature &&
                                                            std::stod(cfg.heat.walls[0][1].temperature) == t_i)),
                 "the Stefan validation needs T_w > T_m >= T_i, and x_max held at T_i when the solid is subcooled");
  const double alpha = ph.conductivity / (ph.density * ph.heat_capacity), length = cfg.domain_max[0] - cfg.domain_min[0];
  const double alpha_s = ph.conductivity_solid / (ph.density * ph.heat_capacity_solid);
  const double st_l = ph.heat_capacity * (t_w - t_m) / ph.latent_heat;
  const double lambda = two_phase ? stefan_lambda_two_phase(st_l, ph.conductivity_solid / ph.conductivity, alpha / alpha_s,
                                                            (t_m - t_i) / (t_w - t_m))
                                  : stefan_lambda_one_phase(st_l);
  auto exact_t = [&](double x, double t, bool liquid) {
    const double eta = (x - cfg.domain_min[0]) / (2 * std::sqrt(alpha * t)), eta_s = eta * std::sqrt(alpha / alpha_s);
    return liquid ? t_w - (t_w - t_m) * std::erf(eta) / std::erf(lambda)
                  : t_i + (t_m - t_i) * std::erfc(eta_s) / std::erfc(lambda * std::sqrt(alpha / alpha_s));
  };
  struct Sample { double t, front, exact, t_err; };
  std::vector<Sample> samples;
  std::vector<std::vector<double>> profile;
  CaseSolver<D, K> s(cfg, cases::fill_fluid<D>(cfg), cases::fill_walls<D>(cfg));
  const RunResult r = run_solver(s, ctx, lc, [&](const CaseSolver<D, K>& sv) {
    const double t = sv.time();
    if (t <= 0) {
      samples.push_back({0, 0, 0, 0});  // the plot's first point
      return;
    }
    const auto& f = sv.fluid();
    double liquid = 0, mass = 0, err = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      liquid += f.liquid_fraction[i] * f.mass[i];
      mass += f.mass[i];
      const double x = f.x[i][0];
      if (f.liquid_fraction[i] >= 1) err = std::max(err, std::abs(f.T[i] - exact_t(x, t, true)));
      else if (two_phase && f.liquid_fraction[i] <= 0 && x - cfg.domain_min[0] <= 0.6 * length)
        err = std::max(err, std::abs(f.T[i] - exact_t(x, t, false)));
    }
    samples.push_back({t, liquid / mass * length, 2 * lambda * std::sqrt(alpha * t), err / (t_w - t_m)});
  });
  // The temperature along x at the end: particle rows (binned) against Neumann.
  const auto& f = s.fluid();
  const int nb = static_cast<int>(std::lround(length / cfg.dx));
  const auto rows = binned<D>(f, 0, cfg.domain_min[0], cfg.dx, nb, [](std::size_t) { return true; }, [&](std::size_t i) { return f.T[i]; });
  const double front_end = samples.empty() ? 0 : samples.back().front;
  for (const auto& [x, temp] : rows) profile.push_back({x, temp, exact_t(x, s.time(), x - cfg.domain_min[0] < front_end)});
  write_csv(ctx.output / "profile.csv", "coord,measured,reference", profile);
  std::vector<std::vector<double>> front_rows;
  for (const auto& sm : samples) front_rows.push_back({sm.t, sm.front, sm.exact});
  write_csv(ctx.output / "front.csv", "t,measured,reference", front_rows);
  write_meta(ctx.output, "phase_change",
             {{"title", cfg.name + (two_phase ? ": two-phase" : ": one-phase") + " Stefan problem, " + std::to_string(nb) +
                            " particles across; t = " + num(s.time()) + " on the right"},
              {"front_label", "front s"}, {"front_reference", "Neumann, lambda = " + num(lambda)},
              {"profile_label", "temperature T"}, {"profile_reference", "Neumann"}, {"profile_xlabel", "x"}});
  plot("phase_change", ctx.output);
  std::vector<Check> checks;
  double t_err_late = 0;
  for (const auto& sm : samples) {
    if (sm.t <= 0) continue;
    std::printf("%s: t = %.3g: front %.5f against %.5f (%+.2f %%), temperature max error %.3g %% of T_w - T_m\n", ctx.name.c_str(), sm.t,
                sm.front, sm.exact, 100 * (sm.front / sm.exact - 1), 100 * sm.t_err);
    char q[64];
    std::snprintf(q, sizeof q, "front_t%.3g", sm.t);
    checks.push_back({q, sm.front, sm.exact, two_phase ? 0.03 : 0.02, true});
    if (two_phase || sm.t > 0.015) t_err_late = std::max(t_err_late, sm.t_err);
  }
  std::printf("%s: t = %.4g after %ld steps, %.3g s, %.3g fluid particle-steps/s\n", ctx.name.c_str(), s.time(), r.steps, r.wall_seconds,
              r.particle_steps_per_second);
  checks.push_back({two_phase ? "temperature_max_error_over_superheat" : "liquid_temperature_max_error_over_superheat_from_t0.02",
                    t_err_late, 0.0, two_phase ? 0.02 : 0.01, false});
  return checks;
}

// The one-dimensional Stefan problem of evaporation (Welch & Wilson 2000; cases/
// stefan_evaporation.toml): a film of vapour on a wall at T_sat + ΔT under saturated liquid,
// δ = 2 β √(α_v t) (validation_cases/stefan_reference.hpp), through the initial film δ0:
//   δ_ref(t) = √(δ0² + 4 β² α_v t).
// The film thickness δ is the vapour's mass per unit width over ρ_v: the film of incompressible
// vapour that Welch & Wilson's solution describes. (The weakly compressible vapour under the
// liquid's weight is 2 % denser, and its volume rings by ±3 % as the liquid column oscillates
// on it; the geometric thickness Σ V / width is printed beside it.) Targets: δ within 3 % at
// each output time (the issue's four); the vapour created plus the mass waiting in the
// interface particles' accumulators equals L⁻¹ × the heat the interface took (1e-9); the
// energy E of engine/schemes/boiling.hpp balances the heat through the wall plus what the
// liquid reservoir supplied (pushing) to 1e-9 of the heat through the wall.
template <int D, class K>
std::vector<Check> stefan_evaporation(Context& ctx, const io::LoadedCase& lc) {
  const SimulationConfig& cfg = lc.config;
  const BoilingConfig& b = cfg.boiling;
  SPHASE_REQUIRE(b.enabled && cfg.heat.walls[1][0].kind == ThermalWallConfig::Kind::Temperature &&
                     cfg.boundary[0][0] == BoundaryKind::Periodic && (D == 2 || cfg.boundary[2][0] == BoundaryKind::Periodic),
                 "the evaporation validation needs a column periodic across y (in x, and z in 3-D) that boils, with y_min at a "
                 "fixed temperature");
  const PhaseConfig& v = cfg.phases[static_cast<std::size_t>(b.vapour)];
  const double t_w = std::stod(cfg.heat.walls[1][0].temperature), dT = t_w - b.saturation_temperature;
  const double beta = evaporation_beta(v.heat_capacity, dT, b.latent_heat);
  double width = 1;  // the column's cross-section (a width in 2-D, an area in 3-D)
  for (int d = 0; d < D; ++d)
    if (d != 1) width *= cfg.domain_max[d] - cfg.domain_min[d];
  const double alpha = v.conductivity / (v.density * v.heat_capacity);
  std::printf("%s: beta = %.10f (Welch & Wilson: beta e^beta^2 erf beta = c_v dT / (L sqrt(pi)))\n", ctx.name.c_str(), beta);
  struct Sample { double t, delta, delta_volume, rho, ref; };
  std::vector<Sample> samples;
  double delta0 = 0, e0 = 0;
  CaseSolver<D, K> s(cfg, cases::fill_fluid<D>(cfg), cases::fill_walls<D>(cfg));
  const RunResult r = run_solver(s, ctx, lc, [&](const CaseSolver<D, K>& sv) {
    const auto sum = Boiling<D, K>::summarise(cfg, sv.fluid());
    const double delta = sum.vapour_mass / (v.density * width), rho = sum.vapour_mass / sum.vapour_volume;
    if (sv.time() <= 0) {
      delta0 = delta;
      e0 = sum.energy;
    }
    samples.push_back({sv.time(), delta, sum.vapour_volume / width, rho, std::sqrt(delta0 * delta0 + 4 * beta * beta * alpha * sv.time())});
  });
  // The temperature across the film at the end against the similarity profile.
  const auto& f = s.fluid();
  const Sample& last = samples.back();
  const double t_sim = last.ref * last.ref / (4 * beta * beta * alpha);  // the similarity time of the final film
  const int nb = static_cast<int>(std::lround((cfg.domain_max[1] - cfg.domain_min[1]) / cfg.dx));
  std::vector<std::vector<double>> profile;
  for (const auto& [y, temp] : binned<D>(f, 1, cfg.domain_min[1], cfg.dx, nb, [](std::size_t) { return true; },
                                         [&](std::size_t i) { return f.T[i]; })) {
    if (y > 1.5 * last.ref) break;
    const double eta = y / (2 * std::sqrt(alpha * t_sim));
    profile.push_back({y, temp, eta < beta ? t_w - dT * std::erf(eta) / std::erf(beta) : b.saturation_temperature});
  }
  write_csv(ctx.output / "profile.csv", "coord,measured,reference", profile);
  std::vector<std::vector<double>> rows;
  for (const auto& sm : samples) rows.push_back({sm.t, sm.delta, sm.ref});
  write_csv(ctx.output / "front.csv", "t,measured,reference", rows);
  write_meta(ctx.output, "phase_change",
             {{"title", cfg.name + ": " + (b.model == BoilingConfig::Model::Pushing ? "pushing" : "mass conserving") + ", dx = " +
                            num(cfg.dx) + " m; t = " + num(s.time()) + " s on the right"},
              {"front_label", "film thickness delta [m]"}, {"front_reference", "Welch & Wilson, beta = " + num(beta)},
              {"profile_label", "temperature T [K]"}, {"profile_reference", "similarity profile"}, {"profile_xlabel", "y [m]"}});
  plot("phase_change", ctx.output);
  std::vector<Check> checks;
  for (const auto& sm : samples) {
    if (sm.t <= 0) continue;
    std::printf("%s: t = %.3g s: film %.5g m against %.5g m (%+.2f %%); its volume per width %.5g m (%+.2f %%), the vapour %+.2f %% denser than rho_v\n",
                ctx.name.c_str(), sm.t, sm.delta, sm.ref, 100 * (sm.delta / sm.ref - 1), sm.delta_volume, 100 * (sm.delta_volume / sm.ref - 1),
                100 * (sm.rho / v.density - 1));
    char q[64];
    std::snprintf(q, sizeof q, "film_t%.3g", sm.t);
    checks.push_back({q, sm.delta, sm.ref, 0.03, true});
  }
  const BoilingTally& tally = s.boiling_tally();
  double waiting = 0;
  for (std::size_t i = 0; i < f.size(); ++i) waiting += f.evaporated_mass[i];
  const double evaporated = tally[BoilingTally::latent] / b.latent_heat;
  const double created = tally[BoilingTally::mass_created] - tally[BoilingTally::mass_absorbed];
  std::printf("%s: vapour created %.6g kg (%g particles), waiting in the accumulators %.4g kg, L^-1 x interface heat %.6g kg\n",
              ctx.name.c_str(), created, tally[BoilingTally::created], waiting, evaporated);
  checks.push_back({"vapour_created_plus_waiting", created + waiting, evaporated, 1e-9, true});
  const double e1 = Boiling<D, K>::summarise(cfg, f).energy;
  const double balance = (e1 - e0) - (s.heat_in() + tally[BoilingTally::reservoir]);
  std::printf("%s: energy E - E0 = %.9g J, heat through the wall %.9g J, reservoir %.9g J: residual %.3g J\n", ctx.name.c_str(), e1 - e0,
              s.heat_in(), tally[BoilingTally::reservoir], balance);
  checks.push_back({"energy_balance_residual_over_wall_heat", std::abs(balance) / std::abs(s.heat_in()), 0.0, 1e-9, false});
  std::printf("%s: t = %.4g after %ld steps, %.3g s, %.3g fluid particle-steps/s\n", ctx.name.c_str(), s.time(), r.steps, r.wall_seconds,
              r.particle_steps_per_second);
  return checks;
}

// The frozen-layer channel (cases/frozen_layer_channel.toml, frozen particles held as walls;
// cases/frozen_layer_channel_pseudo_fluid.toml, the solid a viscous pseudo-fluid): a channel
// between plates at T_c < T_m (y_min) and T_h > T_m, started liquid at T_h, freezes a layer on
// the cooled plate while a body force drives the flow along it. Against the 1-D enthalpy
// solution (validation_cases/stefan_reference.hpp, 400 cells) the layer's thickness at the
// output times up to 0.3 (within 3 % of the steady thickness), and at the end the velocity
// profile against the narrowed channel, the layer a wall (within 3 % of its peak: frozen
// particles, or a pseudo-fluid of μ_s ≥ 100 μ_l), and for a pseudo-fluid against the exact
// steady profile of two viscosities (3 %).
template <int D, class K>
std::vector<Check> frozen_layer(Context& ctx, const io::LoadedCase& lc) {
  const SimulationConfig& cfg = lc.config;
  SPHASE_REQUIRE(D == 2 && cfg.phases.size() == 1 && cfg.heat.enabled && !cfg.heat.conduction_only &&
                     (cfg.phases[0].solid_is_pseudo_fluid() || cfg.phases[0].solid_freezes()) &&
                     cfg.phases[0].solidus == cfg.phases[0].liquidus && cfg.phases[0].conductivity == cfg.phases[0].conductivity_solid &&
                     cfg.boundary[0][0] == BoundaryKind::Periodic && cfg.heat.walls[1][0].kind == ThermalWallConfig::Kind::Temperature &&
                     cfg.heat.walls[1][1].kind == ThermalWallConfig::Kind::Temperature && cfg.gravity[1] == 0 &&
                     cfg.phases[0].density == 1 && cfg.phases[0].heat_capacity == 1 && cfg.phases[0].solidus == 0,
                 "the frozen-layer validation needs a 2-D channel periodic in x of one phase that freezes (frozen or pseudo-fluid; "
                 "rho = c = 1, T_m = 0, k_s = k_l) between plates at fixed temperatures, the body force along x");
  const PhaseConfig& ph = cfg.phases[0];
  const double t_c = std::stod(cfg.heat.walls[1][0].temperature), t_h = std::stod(cfg.heat.walls[1][1].temperature);
  const double t0 = std::stod(cfg.heat.initial_temperature), height = cfg.domain_max[1] - cfg.domain_min[1];
  const bool frozen = ph.solid_freezes();
  const double y_f = height * (0 - t_c) / (t_h - t_c), g = cfg.gravity[0], mu_l = ph.viscosity;
  const double mu_s = frozen ? std::numeric_limits<double>::infinity() : ph.viscosity_solid;
  std::vector<double> times;
  for (double t = cfg.output_interval; t <= std::min(0.3, cfg.t_end) + 1e-9; t += cfg.output_interval) times.push_back(t);
  const auto fd = enthalpy_fd_solid_thickness(400, height, ph.conductivity, ph.latent_heat, t_c, t_h, t0, times);
  std::vector<std::vector<double>> growth;
  CaseSolver<D, K> s(cfg, cases::fill_fluid<D>(cfg), cases::fill_walls<D>(cfg));
  const RunResult r = run_solver(s, ctx, lc, [&](const CaseSolver<D, K>& sv) {
    if (sv.time() <= 0) {
      growth.push_back({0, 0, 0});  // the plot's first point: all liquid
      return;
    }
    const std::size_t k = growth.size() - 1;
    if (k >= times.size()) return;
    double solid = 0, mass = 0;
    for (std::size_t i = 0; i < sv.fluid().size(); ++i) {
      solid += (1 - sv.fluid().liquid_fraction[i]) * sv.fluid().mass[i];
      mass += sv.fluid().mass[i];
    }
    growth.push_back({sv.time(), solid / mass * height, fd[k]});
  });
  const double rho_g = ph.density * g;
  auto narrowed = [&](double y) {
    y -= cfg.domain_min[1];
    return y <= y_f ? 0.0 : rho_g / (2 * mu_l) * (y - y_f) * (height - y);
  };
  // Two viscosities (the pseudo-fluid; a frozen layer is the limit μ_s → ∞, the narrowed channel).
  const double y0 = frozen ? 0.0 : (y_f * y_f / (2 * mu_s) + (height * height - y_f * y_f) / (2 * mu_l)) / (y_f / mu_s + (height - y_f) / mu_l);
  auto exact = [&](double y) {
    if (frozen) return narrowed(y);
    y -= cfg.domain_min[1];
    if (y <= y_f) return rho_g / mu_s * (y0 * y - y * y / 2);
    return rho_g / mu_s * (y0 * y_f - y_f * y_f / 2) + rho_g / mu_l * (y0 * (y - y_f) - (y * y - y_f * y_f) / 2);
  };
  double peak = 0;
  for (int k = 0; k <= 1000; ++k) peak = std::max(peak, exact(cfg.domain_min[1] + k * height / 1000));
  const double peak_narrowed = narrowed(cfg.domain_min[1] + 0.5 * (height + y_f));
  const auto& f = s.fluid();
  const int nb = static_cast<int>(std::lround(height / cfg.dx));
  const auto rows = binned<D>(f, 1, cfg.domain_min[1], cfg.dx, nb, [](std::size_t) { return true; }, [&](std::size_t i) { return f.v[i][0]; });
  double err = 0, err_narrowed = 0, growth_err = 0;
  std::vector<std::vector<double>> profile;
  for (const auto& [y, u] : rows) {
    err = std::max(err, std::abs(u - exact(y)) / peak);
    err_narrowed = std::max(err_narrowed, std::abs(u - narrowed(y)) / peak_narrowed);
    profile.push_back({y, u, exact(y)});
  }
  for (const auto& gr : growth) {
    if (gr[0] <= 0) continue;
    growth_err = std::max(growth_err, std::abs(gr[1] - gr[2]) / y_f);
    std::printf("%s: t = %.3g: layer %.4f against %.4f (1-D enthalpy solution), %+.2f %% of the steady %.4g\n", ctx.name.c_str(), gr[0],
                gr[1], gr[2], 100 * (gr[1] - gr[2]) / y_f, y_f);
  }
  write_csv(ctx.output / "profile.csv", "coord,measured,reference", profile);
  write_csv(ctx.output / "front.csv", "t,measured,reference", growth);
  write_meta(ctx.output, "phase_change",
             {{"title", cfg.name + (frozen ? std::string(": frozen particles") : ": pseudo-fluid, mu_s/mu_l = " + num(mu_s / mu_l)) +
                            ", " + std::to_string(nb) + " particles across; t = " + num(s.time()) + " on the right"},
              {"front_label", "frozen layer's thickness"}, {"front_reference", "1-D enthalpy solution"},
              {"profile_label", "velocity u_x"},
              {"profile_reference", frozen ? "narrowed channel (the layer a wall)" : "exact, two viscosities"}, {"profile_xlabel", "y"}});
  plot("phase_change", ctx.output);
  std::printf("%s: t = %.4g after %ld steps, %.3g s, %.3g fluid particle-steps/s: velocity max error %.2f %% of the peak %.4g "
              "(two viscosities), %.2f %% against the narrowed channel (peak %.4g); layer's growth max error %.2f %% of %.4g\n",
              ctx.name.c_str(), s.time(), r.steps, r.wall_seconds, r.particle_steps_per_second, 100 * err, peak, 100 * err_narrowed,
              peak_narrowed, 100 * growth_err, y_f);
  std::vector<Check> checks{{"layer_growth_max_error_over_steady_thickness", growth_err, 0.0, 0.03, false}};
  if (!frozen) checks.push_back({"velocity_max_error_over_peak_two_viscosities", err, 0.0, 0.03, false});
  if (mu_s >= 100 * mu_l) checks.push_back({"velocity_max_error_over_peak_narrowed_channel", err_narrowed, 0.0, 0.03, false});
  return checks;
}

// 6. Differentially heated square cavity (paper eqs. 37-41, Figs. 7-8), hot wall x = 0 (T* = 1),
// cold wall x = 1 (T* = 0), adiabatic top and bottom, run to its steady state. Against de Vahl
// Davis (1983) at Ra = 1e5, Pr = 0.71 (REFERENCES.md): mean Nu 4.519, Nu max 7.717 at y = 0.081
// on the hot wall (by the cavity's centro-symmetry at y = 0.919 on the cold wall), u_max 34.73
// at y = 0.855 on x = 0.5, v_max 68.59 at x = 0.066 on y = 0.5. Nu from the wall heat flux
// (diagnostics/wall_heat_flux.hpp), velocities by SPH interpolation on the mid-lines.
template <int D, class K>
std::vector<Check> heated_cavity(Context& ctx, const io::LoadedCase& lc) {
  const SimulationConfig& cfg = lc.config;
  SPHASE_REQUIRE(D == 2 && cfg.heat.enabled && cfg.phases.size() == 1 &&
                     cfg.heat.walls[0][0].temperature == "1" && cfg.heat.walls[0][1].temperature == "0",
                 "the cavity validation needs a 2-D one-phase case with T = 1 on x_min and T = 0 on x_max");
  CaseSolver<D, K> s(cfg, cases::fill_fluid<D>(cfg), cases::fill_walls<D>(cfg));
  const RunResult r = run_solver(s, ctx, lc);
  std::printf("%s: %s at t* = %.4g after %ld steps, %.3g s, %.3g fluid particle-steps/s (%zu fluid particles)\n",
              ctx.name.c_str(), r.steady ? "steady state" : "NOT steady", s.time(), r.steps, r.wall_seconds,
              r.particle_steps_per_second, r.fluid_particles);
  const auto& f = s.fluid();
  const auto& w = s.walls();
  std::vector<Real> k;
  for (const auto& ph : cfg.phases) k.push_back(ph.conductivity);
  const Real h = s.kernel().h;
  const Real L = cfg.domain_max[1] - cfg.domain_min[1];
  // The steady state of moving particles fluctuates about its mean (the local wall flux of a
  // bin one spacing wide by a few per cent as particles pass): the wall Nusselt numbers and the
  // mid-line velocities are averaged over one more steady window after the steady state,
  // sampled every 50 steps (the run's own end state is the first sample).
  WallNusselt cold, hot, cold_particle;
  std::vector<Sample<D>> vline, hline;
  int samples = 0;
  auto sample = [&] {
    const Real s02 = ConductionClearyMonaghan1999::volume_scale2<D>(s.kernel(), cfg.dx);
    const auto c = wall_nusselt_through_surface<D>(f, w, s.fluid_cells(), s.kernel(), k, 1e-4 * h * h, s02, 1,
                                                   cfg.domain_max[0], 1, cfg.domain_min[1], cfg.domain_max[1], cfg.dx, L, k[0], 1.0);
    const auto ho = wall_nusselt_through_surface<D>(f, w, s.fluid_cells(), s.kernel(), k, 1e-4 * h * h, s02, 0,
                                                    cfg.domain_min[0], 1, cfg.domain_min[1], cfg.domain_max[1], cfg.dx, L, k[0], 1.0);
    // Cross-check: each wall particle's heat binned at its own position.
    const auto inflow = wall_heat_inflow<D>(f, w, s.fluid_cells(), s.kernel(), k, 1e-4 * h * h, s02);
    const auto cp = wall_nusselt<D>(w, inflow, 1, 1, cfg.domain_min[1], cfg.domain_max[1], cfg.dx, L, k[0], 1.0);
    // Mid-line velocities (Shepard interpolation, 401 points).
    const auto vl = sample_line<D>(f, s.fluid_cells(), s.kernel(), Vec<D>{{0.5, 0.0}}, Vec<D>{{0.5, 1.0}}, 401);
    const auto hl = sample_line<D>(f, s.fluid_cells(), s.kernel(), Vec<D>{{0.0, 0.5}}, Vec<D>{{1.0, 0.5}}, 401);
    if (samples == 0) {
      cold = c; hot = ho; cold_particle = cp; vline = vl; hline = hl;
    } else {
      for (std::size_t b = 0; b < c.nu.size(); ++b) { cold.nu[b] += c.nu[b]; hot.nu[b] += ho.nu[b]; cold_particle.nu[b] += cp.nu[b]; }
      cold.mean += c.mean; hot.mean += ho.mean;
      for (std::size_t i = 0; i < vl.size(); ++i) { vline[i].v += vl[i].v; hline[i].v += hl[i].v; }
    }
    ++samples;
  };
  sample();
  const Real t_end = s.time() + cfg.steady_window;
  for (long n = 1; s.time() < t_end; ++n) {
    s.step();
    if (n % 50 == 0) sample();
  }
  const Real inv = Real(1) / samples;
  for (std::size_t b = 0; b < cold.nu.size(); ++b) { cold.nu[b] *= inv; hot.nu[b] *= inv; cold_particle.nu[b] *= inv; }
  cold.mean *= inv; hot.mean *= inv;
  for (std::size_t i = 0; i < vline.size(); ++i) { vline[i].v *= inv; hline[i].v *= inv; }
  std::printf("%s: averaged over %d samples from t* = %.4g to %.4g\n", ctx.name.c_str(), samples, t_end - cfg.steady_window, s.time());
  std::size_t imax = 0;
  for (std::size_t b = 0; b < cold.nu.size(); ++b)
    if (cold.nu[b] > cold.nu[imax]) imax = b;
  const Real nu_max = cold.nu[imax], y_nu_max = cold.s[imax];
  const Real nu_min = *std::min_element(cold.nu.begin(), cold.nu.end());
  Real u_max = -1e300, y_u = 0, v_max = -1e300, x_v = 0;
  for (const auto& p : vline)
    if (p.v[0] > u_max) { u_max = p.v[0]; y_u = p.x[1]; }
  for (const auto& p : hline)
    if (p.v[1] > v_max) { v_max = p.v[1]; x_v = p.x[0]; }
  std::printf("%s: cold wall Nu_mean %.4f, hot wall Nu_mean %.4f (balance %.2g); Nu_max %.4f at y = %.4f (reference 7.717 at "
              "1 - 0.081 = 0.919), Nu_min %.4f (reference 0.729); u_max %.3f at y = %.4f (34.73 at 0.855), v_max %.3f at x = %.4f "
              "(68.59 at 0.066); Wan et al. (2001) Nu mean 4.598 (REFERENCES.md: from memory)\n",
              ctx.name.c_str(), cold.mean, -hot.mean, (cold.mean + hot.mean) / cold.mean, nu_max, y_nu_max, nu_min, u_max, y_u,
              v_max, x_v);
  {
    std::size_t jmax = 0;
    for (std::size_t b = 0; b < cold_particle.nu.size(); ++b)
      if (cold_particle.nu[b] > cold_particle.nu[jmax]) jmax = b;
    std::printf("%s: cross-check, each wall particle's heat binned at its own position: Nu_max %.4f at y = %.4f, Nu_min %.4f\n",
                ctx.name.c_str(), cold_particle.nu[jmax], cold_particle.s[jmax],
                *std::min_element(cold_particle.nu.begin(), cold_particle.nu.end()));
  }
  std::vector<std::vector<double>> rows;
  for (std::size_t b = 0; b < cold.nu.size(); ++b)
    rows.push_back({cold.s[b], cold.nu[b], -hot.nu[cold.nu.size() - 1 - b], cold_particle.nu[b]});
  write_csv(ctx.output / "nusselt_cold_wall.csv", "y,nu_cold,nu_hot_mirrored,nu_cold_by_wall_particle", rows);
  rows.clear();
  for (std::size_t i = 0; i < f.size(); ++i) rows.push_back({f.x[i][0], f.x[i][1], f.v[i][0], f.v[i][1], f.T[i]});
  write_csv(ctx.output / "fields.csv", "x,y,u,v,T", rows);
  rows.clear();
  for (std::size_t i = 0; i < vline.size(); ++i) rows.push_back({vline[i].x[1], vline[i].v[0], hline[i].x[0], hline[i].v[1]});
  write_csv(ctx.output / "midlines.csv", "y,u_on_x05,x,v_on_y05", rows);
  char title[160];
  std::snprintf(title, sizeof title, "%s (%dx%d): t* = %.3g", cfg.name.c_str(), int(std::lround(1 / cfg.dx)),
                int(std::lround(1 / cfg.dx)), s.time());
  write_meta(ctx.output, "cavity", {{"title", title}});
  plot("heated_cavity", ctx.output);
  return {{"steady_state_reached", double(r.steady), 1.0, 0.0, false},
          {"nu_mean_cold_wall", cold.mean, 4.519, 0.02, true},
          {"nu_max_cold_wall", nu_max, 7.717, 0.03, true},
          {"u_max_vertical_midline", u_max, 34.73, 0.03, true},
          {"v_max_horizontal_midline", v_max, 68.59, 0.03, true}};
}

// ---------------------------------------------------------------------------------------------
// 7. Onset of Rayleigh-Benard convection: growth or decay of a small perturbation of the
// conduction profile at two Rayleigh numbers on either side of the linear-stability value
// 1707.76 of rigid-rigid plates (Chandrasekhar 1961). The perturbation's amplitude is its
// projection on the roll mode of the case's initial perturbation, in either horizontal phase
// (a periodic layer lets the rolls drift),
//   B(t) = |Σ_b V_b (T_b − (1 − y_b)) sin(π y_b) e^{iπ x_b}|,
// (sound waves, uniform along x, do not project on it); its growth rate sigma (B ~ exp(sigma t),
// least squares of ln |B| over t in [0.5, 1.5], after the faster modes have decayed) is
// interpolated to sigma = 0. The start is in hydrostatic balance with the buoyancy.
// The perturbation is 0.001 (the case's 0.01 scaled down), so that the mode stays linear over
// the fit: at 0.01 the Ra = 1500 decay came out −1.13 instead of −1.28, and at Ra = 1900 the
// rate jumps once B reaches about e^-5 (the particles moved by a sizeable part of a spacing).
// The growth rates are compared with linear stability (validation/rayleigh_benard_linear_-
// stability.py, an independent finite-difference eigenproblem): sigma = −1.440 at Ra = 1500 and
// +1.259 at 1900, so d sigma/d Ra = 0.006747 across the bracket; its SPH value is checked to
// 10 %. (Before the corrected conduction and the difference pressure term the roll reversed its
// sign periodically, and this slope came out about half of linear theory's.)
template <int D, class K>
std::vector<Check> rayleigh_benard_onset(Context& ctx, const io::LoadedCase&) {
  const double ras[2] = {1500, 1900};
  const double theory[2] = {-1.4400, 1.2588};  // validation/rayleigh_benard_linear_stability.py 1500 1900
  double sigma[2] = {0, 0};
  std::vector<std::vector<double>> series[2];
  for (int k = 0; k < 2; ++k) {
    Context sub = ctx;
    sub.sets.push_back("heat.nondimensional.rayleigh=" + std::to_string(ras[k]));
    sub.sets.push_back("time.end=1.5");
    sub.sets.push_back("eos.sound_speed=100");
    sub.sets.push_back("heat.initial_temperature=\"1 - y + 0.001*sin(pi*y)*cos(pi*x)\"");
    sub.output = ctx.output / ("ra" + std::to_string(int(ras[k])));
    const auto lc = load("rayleigh_benard", sub);
    CaseSolver<D, K> s(lc.config, cases::fill_fluid<D>(lc.config), cases::fill_walls<D>(lc.config));
    fs::create_directories(sub.output);
    std::vector<double> t, logb;
    run_solver(s, sub, lc, [&](const CaseSolver<D, K>& sv) {
      const auto& f = sv.fluid();
      double bc = 0, bs = 0;
      for (std::size_t i = 0; i < f.size(); ++i) {
        const double dT = f.vol[i] * (f.T[i] - (1 - f.x[i][1])) * std::sin(pi * f.x[i][1]);
        bc += dT * std::cos(pi * f.x[i][0]);
        bs += dT * std::sin(pi * f.x[i][0]);
      }
      const double b = std::hypot(bc, bs);
      series[k].push_back({sv.time(), std::log(std::max(std::abs(b), 1e-300))});
      if (sv.time() >= 0.5 - 1e-9) { t.push_back(sv.time()); logb.push_back(std::log(std::abs(b))); }
    });
    SPHASE_REQUIRE(t.size() >= 3, "rayleigh_benard_onset: too few samples in the fit window");
    const double n = double(t.size());
    double st = 0, sl = 0, stt = 0, stl = 0;
    for (std::size_t i = 0; i < t.size(); ++i) { st += t[i]; sl += logb[i]; stt += t[i] * t[i]; stl += t[i] * logb[i]; }
    sigma[k] = (n * stl - st * sl) / (n * stt - st * st);
    std::printf("%s: Ra = %g: growth rate of the roll mode sigma = %.4g (in units of a/L^2; linear stability %.4g), "
                "from %zu samples of ln|B| over t in [0.5, 1.5]\n",
                ctx.name.c_str(), ras[k], sigma[k], theory[k], t.size());
  }
  const double ra_c = ras[0] - sigma[0] * (ras[1] - ras[0]) / (sigma[1] - sigma[0]);
  const double slope = (sigma[1] - sigma[0]) / (ras[1] - ras[0]), slope_theory = (theory[1] - theory[0]) / (ras[1] - ras[0]);
  std::printf("%s: critical Rayleigh number by interpolation %.1f (linear stability 1707.76); d sigma/d Ra = %.5g (linear "
              "stability %.5g)\n", ctx.name.c_str(), ra_c, slope, slope_theory);
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < std::min(series[0].size(), series[1].size()); ++i)
    rows.push_back({series[0][i][0], series[0][i][1], series[1][i][1]});
  write_csv(ctx.output / "series.csv", "t,ln_mode_amplitude_ra1500,ln_mode_amplitude_ra1900", rows);
  write_meta(ctx.output, "series", {{"title", "Rayleigh-Benard onset: ln |B| of the roll mode (B ~ exp(sigma t))"}});
  plot("timeseries", ctx.output);
  return {{"decays_below_onset_ra1500", double(sigma[0] < 0), 1.0, 0.0, false},
          {"grows_above_onset_ra1900", double(sigma[1] > 0), 1.0, 0.0, false},
          {"critical_rayleigh", ra_c, 1707.76, 0.03, true},
          {"growth_rate_per_rayleigh", slope, slope_theory, 0.10, true}};
}

// ---------------------------------------------------------------------------------------------
// 8. Steady Rayleigh-Benard rolls: the Nusselt number of the case's layer (rigid isothermal
// plates, periodic sideways) at Ra = 1e4 and 5e4, Pr = 0.71, against Clever & Busse (1974),
// J. Fluid Mech. 65, 625-645, Table 1 (two-dimensional rolls, rigid plates, Pr = 0.71, wavenumber
// 3.117): Nu = 2.661 and 4.245. The case's length 2 gives one roll pair at wavenumber pi, 0.8 %
// above theirs (validation/rayleigh_benard_nusselt.sh also runs 3.117). First a conduction check
// at Ra = 1000, below the onset: Nu = 1.
// Nu of each plate from its wall heat flux (diagnostics/wall_heat_flux.hpp),
//   Nu = Q_plate L / (k ΔT L_x),
// and, as a cross-check, from the volume average of the convective flux,
//   Nu_vol = 1 + <v_y T> L / (κ ΔT)   (κ = k / (ρ c); the conductive part averages to ΔT / L).
// Each is averaged over the samples at the output times of the run's second half (the rolls are
// steady from t = 0.3 L^2/a); steady means the plates' mean Nu of the window's two halves differ
// by less than 1 %.
template <int D, class K>
std::vector<Check> rayleigh_benard_nusselt(Context& ctx, const io::LoadedCase&, int nruns) {
  struct RunSpec { double ra, c, end, ref; };
  const RunSpec runs[3] = {{1000, 300, 1.0, 1.0}, {1e4, 300, 2.0, 2.661}, {5e4, 700, 2.0, 4.245}};
  std::vector<Check> checks;
  std::vector<std::vector<double>> series[3];
  for (int k = 0; k < nruns; ++k) {
    Context sub = ctx;
    sub.sets.insert(sub.sets.begin(), {"heat.nondimensional.rayleigh=" + std::to_string(runs[k].ra),
                                       "eos.sound_speed=" + std::to_string(runs[k].c), "time.end=" + std::to_string(runs[k].end),
                                       "output.interval=0.02"});
    sub.output = ctx.output / ("ra" + std::to_string(int(runs[k].ra)));
    const auto lc = load("rayleigh_benard", sub);
    const SimulationConfig& cfg = lc.config;
    SPHASE_REQUIRE(D == 2 && cfg.heat.enabled && cfg.phases.size() == 1 && cfg.heat.walls[1][0].temperature == "1" &&
                       cfg.heat.walls[1][1].temperature == "0",
                   "the Rayleigh-Benard validation needs a 2-D one-phase layer with T = 1 on y_min and T = 0 on y_max");
    CaseSolver<D, K> s(cfg, cases::fill_fluid<D>(cfg), cases::fill_walls<D>(cfg));
    fs::create_directories(sub.output);
    const double L = cfg.domain_max[1] - cfg.domain_min[1];
    const auto& ph = cfg.phases[0];
    const double kappa = ph.conductivity / (ph.density * ph.heat_capacity);
    std::vector<double> nu_hot, nu_cold, nu_vol;
    const RunResult r = run_solver(s, sub, lc, [&](const CaseSolver<D, K>& sv) {
      const auto& f = sv.fluid();
      const Real h = sv.kernel().h;
      const auto inflow = wall_heat_inflow<D>(f, sv.walls(), sv.fluid_cells(), sv.kernel(), {ph.conductivity}, 1e-4 * h * h,
                                            ConductionClearyMonaghan1999::volume_scale2<D>(sv.kernel(), cfg.dx));
      const auto hot = wall_nusselt<D>(sv.walls(), inflow, 2, 0, cfg.domain_min[0], cfg.domain_max[0], cfg.dx, L, ph.conductivity, 1.0);
      const auto cold = wall_nusselt<D>(sv.walls(), inflow, 3, 0, cfg.domain_min[0], cfg.domain_max[0], cfg.dx, L, ph.conductivity, 1.0);
      double vt = 0, vol = 0;
      for (std::size_t i = 0; i < f.size(); ++i) { vt += f.vol[i] * f.v[i][1] * f.T[i]; vol += f.vol[i]; }
      const double nv = 1 + vt / vol * L / kappa;
      series[k].push_back({sv.time(), 0.5 * (cold.mean - hot.mean), nv});
      if (sv.time() >= 0.5 * runs[k].end - 1e-9) { nu_hot.push_back(-hot.mean); nu_cold.push_back(cold.mean); nu_vol.push_back(nv); }
    });
    const auto mean = [](const std::vector<double>& v) { double a = 0; for (double x : v) a += x; return v.empty() ? NAN : a / double(v.size()); };
    // Steadiness: the plates' mean Nu over the first and the second half of the window.
    std::vector<double> m1, m2;
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < nu_hot.size(); ++i) {
      const double m = 0.5 * (nu_hot[i] + nu_cold[i]);
      (2 * i < nu_hot.size() ? m1 : m2).push_back(m);
      lo = std::min(lo, m);
      hi = std::max(hi, m);
    }
    const double nu = 0.5 * (mean(nu_hot) + mean(nu_cold));
    const double drift = std::abs(mean(m2) - mean(m1)) / nu;
    std::printf("%s: Ra = %g: Nu hot plate %.4f, cold plate %.4f, mean %.4f over t in [%g, %g] (%zu samples; drift between its "
                "halves %.2g %%, samples within %.2g %%), volume average %.4f; reference %.4f (%s); %ld steps, %.3g s, %.3g fluid "
                "particle-steps/s\n",
                ctx.name.c_str(), runs[k].ra, mean(nu_hot), mean(nu_cold), nu, 0.5 * runs[k].end, runs[k].end, nu_hot.size(),
                100 * drift, 100 * (hi - lo) / nu, mean(nu_vol), runs[k].ref, k == 0 ? "conduction" : "Clever & Busse 1974, Table 1",
                r.steps, r.wall_seconds, r.particle_steps_per_second);
    std::fflush(stdout);
    const std::string tag = "ra" + std::to_string(int(runs[k].ra));
    if (k == 0) {
      checks.push_back({"nu_conduction_" + tag, nu, 1.0, 0.01, true});
    } else {
      checks.push_back({"nu_plates_" + tag, nu, runs[k].ref, 0.02, true});
      checks.push_back({"nu_volume_average_" + tag, mean(nu_vol), runs[k].ref, 0.03, true});
      checks.push_back({"nu_drift_" + tag, drift, 0.0, 0.01, false});
    }
  }
  std::vector<std::vector<double>> rows, ref;
  std::size_t n = 0;
  for (const auto& sr : series) n = std::max(n, sr.size());
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> row{NAN};
    for (const auto& sr : series) {
      if (i < sr.size()) { row[0] = sr[i][0]; row.push_back(sr[i][1]); row.push_back(sr[i][2]); }
      else { row.push_back(NAN); row.push_back(NAN); }
    }
    rows.push_back(row);
  }
  std::string header = "t";
  for (const auto& run : runs) {
    const std::string ra = std::to_string(int(run.ra));
    header += ",nu_plates_ra" + ra + ",nu_volume_ra" + ra;
  }
  write_csv(ctx.output / "series.csv", header, rows);
  for (double t : {0.0, 2.0}) {
    ref.push_back({t});
    for (const auto& run : runs) { ref.back().push_back(run.ref); ref.back().push_back(run.ref); }
  }
  write_csv(ctx.output / "series_reference.csv", header, ref);
  write_meta(ctx.output, "series", {{"title", "Rayleigh-Benard, Pr = 0.71: Nu against Clever & Busse (1974)"}, {"xlabel", "t (L^2/a)"}});
  plot("timeseries", ctx.output);
  return checks;
}

template <class F>
Body dispatch_case(std::string case_name, F f) {
  return [case_name, f](Context& ctx) {
    const auto lc = load(case_name, ctx);
    return dispatch(lc.config, [&]<int D, class K>() { return f.template operator()<D, K>(ctx, lc); });
  };
}

const std::vector<Validation>& registry() {
  static const std::vector<Validation> all{
      {"hydrostatic_free_surface", "liquid tank with a free surface (continuity density): pressure within 1 % of hydrostatic",
       dispatch_case("hydrostatic_free_surface", []<int D, class K>(Context& c, const io::LoadedCase& lc) { return hydrostatic<D, K>(c, lc, false); })},
      {"hydrostatic_gas_liquid", "closed tank, liquid under gas at density ratio 1000 (summation, gas gamma 1.4)",
       dispatch_case("hydrostatic_gas_liquid", []<int D, class K>(Context& c, const io::LoadedCase& lc) { return hydrostatic<D, K>(c, lc, true); })},
      {"hydrostatic_tank", "closed liquid tank at rest (the case's scheme): pressure within 1 % of hydrostatic, final speed below 1 % of sqrt(g H)",
       dispatch_case("hydrostatic_tank", []<int D, class K>(Context& c, const io::LoadedCase& lc) { return hydrostatic<D, K>(c, lc, false); })},
      {"hydrostatic_tank_schemes", "closed liquid tank with WCSPH and the projections (PPS, PPS + density correction, GPS, GPS + correction): pressure within 1 % of rho g H",
       dispatch_case("hydrostatic_tank", []<int D, class K>(Context& c, const io::LoadedCase& lc) { return hydrostatic_schemes<D, K>(c, lc); })},
      {"poiseuille_re0.1", "Poiseuille flow at Re=0.1: profile within 1 % of the analytic transient and steady solutions",
       dispatch_case("poiseuille_re0.1", []<int D, class K>(Context& c, const io::LoadedCase& lc) { return poiseuille<D, K>(c, lc); })},
      {"poiseuille_re10", "Poiseuille flow at Re=10: profile within 1 % of the analytic transient and steady solutions",
       dispatch_case("poiseuille_re10", []<int D, class K>(Context& c, const io::LoadedCase& lc) { return poiseuille<D, K>(c, lc); })},
      {"rayleigh_taylor", "the paper's Rayleigh-Taylor case: mass and interface vs Grenier et al. (2009) at t=1,3,5",
       dispatch_case("rayleigh_taylor", []<int D, class K>(Context& c, const io::LoadedCase& lc) { return rayleigh_taylor<D, K>(c, lc); })},
      {"rayleigh_taylor_growth", "Rayleigh-Taylor small-amplitude growth rate (periodic sides) against the exact linear theory of two viscous fluids (within 3 %)",
       dispatch_case("rayleigh_taylor_linear", []<int D, class K>(Context& c, const io::LoadedCase& lc) { return rayleigh_taylor_growth<D, K>(c, lc); })},
      {"heat_slab", "conduction in a homogeneous slab (paper Fig. 4): T at t=10 against eqs. 35-36 at 25, 50, 100 particles",
       dispatch_case("heat_slab", []<int D, class K>(Context& c, const io::LoadedCase& lc) { return heat_slab<D, K>(c, lc); })},
      {"heat_slab_inhomogeneous", "conduction across two materials (paper Fig. 5): T at t=10 against eqs. 35-36",
       dispatch_case("heat_slab_inhomogeneous", []<int D, class K>(Context& c, const io::LoadedCase& lc) { return heat_slab<D, K>(c, lc); })},
      {"heated_cavity", "differentially heated cavity Ra=1e5 Pr=0.71 (paper Figs. 7-8): Nu and mid-line velocities vs de Vahl Davis",
       dispatch_case("heated_cavity", []<int D, class K>(Context& c, const io::LoadedCase& lc) {
         if constexpr (D == 2) return heated_cavity<D, K>(c, lc);
         else { throw Error("the heated cavity validation is 2-D"); return std::vector<Check>{}; }
       })},
      {"stefan_one_phase", "one-phase Stefan problem, St = 1: the melting front against Neumann within 2 %, the liquid temperatures within 1 % of the superheat",
       dispatch_case("stefan_one_phase", []<int D, class K>(Context& c, const io::LoadedCase& lc) {
         if constexpr (D == 2) return stefan<D, K>(c, lc);
         else { throw Error("the Stefan validation is 2-D"); return std::vector<Check>{}; }
       })},
      {"stefan_evaporation", "Stefan problem of evaporation (Welch & Wilson 2000), water and steam, 5 K: the film within 3 %, the mass and energy balances",
       dispatch_case("stefan_evaporation", []<int D, class K>(Context& c, const io::LoadedCase& lc) {
         return stefan_evaporation<D, K>(c, lc);
       })},
      {"stefan_two_phase", "two-phase Stefan problem, St_l = St_s = 1: the front against Neumann within 3 %",
       dispatch_case("stefan_two_phase", []<int D, class K>(Context& c, const io::LoadedCase& lc) {
         if constexpr (D == 2) return stefan<D, K>(c, lc);
         else { throw Error("the Stefan validation is 2-D"); return std::vector<Check>{}; }
       })},
      {"frozen_layer_channel", "a channel flow freezing a layer of frozen particles on its cooled wall: the growth against the 1-D enthalpy solution, the narrowed channel's profile within 3 %",
       dispatch_case("frozen_layer_channel", []<int D, class K>(Context& c, const io::LoadedCase& lc) {
         if constexpr (D == 2) return frozen_layer<D, K>(c, lc);
         else { throw Error("the frozen-layer validation is 2-D"); return std::vector<Check>{}; }
       })},
      {"frozen_layer_channel_pseudo_fluid", "the same with the solid a viscous pseudo-fluid (mu_s = 10 mu_l): the exact two-viscosity profile within 3 %",
       dispatch_case("frozen_layer_channel_pseudo_fluid", []<int D, class K>(Context& c, const io::LoadedCase& lc) {
         if constexpr (D == 2) return frozen_layer<D, K>(c, lc);
         else { throw Error("the frozen-layer validation is 2-D"); return std::vector<Check>{}; }
       })},
      {"vertical_slot", "natural convection in a vertical slot, Ra = 1e3, Pr = 0.71: the exact cubic velocity profile within 2 %, the conduction profile within 1 %",
       dispatch_case("vertical_slot", []<int D, class K>(Context& c, const io::LoadedCase& lc) {
         if constexpr (D == 2) return vertical_slot<D, K>(c, lc);
         else { throw Error("the slot validation is 2-D"); return std::vector<Check>{}; }
       })},
      {"heated_cavity_non_boussinesq", "the heated cavity with the non-Boussinesq reference-density form (Szewc et al. 2011)",
       dispatch_case("heated_cavity_non_boussinesq", []<int D, class K>(Context& c, const io::LoadedCase& lc) {
         if constexpr (D == 2) return heated_cavity<D, K>(c, lc);
         else { throw Error("the heated cavity validation is 2-D"); return std::vector<Check>{}; }
       })},
      {"rayleigh_benard_onset", "onset of Rayleigh-Benard convection: growth/decay at Ra = 1500 and 1900, critical Ra vs 1707.76",
       dispatch_case("rayleigh_benard", []<int D, class K>(Context& c, const io::LoadedCase& lc) { return rayleigh_benard_onset<D, K>(c, lc); })},
      {"rayleigh_benard_nusselt", "steady Rayleigh-Benard rolls at Ra = 1e4 and 5e4, Pr = 0.71: Nu within 2 % of Clever & Busse (1974); conduction Nu = 1 at Ra = 1000",
       dispatch_case("rayleigh_benard", []<int D, class K>(Context& c, const io::LoadedCase& lc) {
         if constexpr (D == 2) return rayleigh_benard_nusselt<D, K>(c, lc, 3);
         else { throw Error("the Rayleigh-Benard validation is 2-D"); return std::vector<Check>{}; }
       })},
      {"rayleigh_benard_nusselt_ra1e4", "the Rayleigh-Benard Nusselt validation at Ra = 1000 (conduction) and 1e4 only",
       dispatch_case("rayleigh_benard", []<int D, class K>(Context& c, const io::LoadedCase& lc) {
         if constexpr (D == 2) return rayleigh_benard_nusselt<D, K>(c, lc, 2);
         else { throw Error("the Rayleigh-Benard validation is 2-D"); return std::vector<Check>{}; }
       })},
      {"square_droplet", "square-to-circle droplet (CSF surface tension), density ratio 1: pressure jump within 1 % of sigma/R",
       [](Context& c) { return square_droplet("square_droplet", c.output, c.sets, 0.01); }},
      {"square_droplet_ratio1000", "square-to-circle droplet at density ratio 1000 (settled by damping to t = 6): pressure jump within 2 % of sigma/R",
       [](Context& c) { return square_droplet("square_droplet_ratio1000", c.output, c.sets, 0.02); }},
      {"square_droplet_capillary_stress", "square-to-circle droplet with the capillary stress of Hu & Adams (2006): pressure jump within 1 % of sigma/R",
       [](Context& c) { return square_droplet("square_droplet_capillary_stress", c.output, c.sets, 0.01); }},
      {"cube_to_sphere", "cube-to-sphere droplet, 3-D (CSF surface tension), 30^3: pressure jump within 3 % of 2 sigma/R",
       [](Context& c) { return square_droplet("cube_to_sphere", c.output, c.sets, 0.03); }},
      {"hysing_case1", "rising bubble of Hysing et al. (2009), test case 1: circularity, rise velocity, centroid vs MooNMD (2 %, times 5 %)",
       [](Context& c) { return hysing_case1("hysing_case1", c.output, c.sets); }},
      {"hysing_case2", "rising bubble of Hysing et al. (2009), test case 2, density ratio 1000: first max of the rise velocity, circularity at t = 1.25, centroid at t = 3 vs MooNMD (3 %, time 5 %)",
       [](Context& c) { return hysing_case2("hysing_case2", c.output, c.sets); }},
      {"oscillating_drop", "2-D drop oscillating in its mode n = 2, density ratio 1: period (2 %) and decay rate (10 %) against the viscous normal mode",
       [](Context& c) { return oscillating_drop("oscillating_drop", c.output, c.sets); }},
      {"rising_bubble_paper", "the paper's air bubble in water (Fig. 3): Re 1000, Eo 200, density ratio 1000; stable to t = 6, phase masses exact, gas volume consistent with its interior pressure (1 %)",
       [](Context& c) { return rising_bubble_paper("rising_bubble_paper", c.output, c.sets); }},
      {"smoke_3d", "3-D two-phase smoke test (a few thousand particles, a few steps)",
       dispatch_case("smoke_3d", []<int D, class K>(Context& c, const io::LoadedCase& lc) { return smoke<D, K>(c, lc); })},
  };
  return all;
}

}  // namespace

int list() {
  for (const auto& v : registry()) std::printf("%-28s %s\n", v.name.c_str(), v.description.c_str());
  return 0;
}

int run(const std::string& name, const std::filesystem::path& output, const std::vector<std::string>& sets) {
  for (const auto& v : registry()) {
    if (v.name != name) continue;
    Context ctx{name, output, sets};
    fs::create_directories(output);
    const auto checks = v.body(ctx);
    std::printf("sphase: output in %s (open fluid.pvd in ParaView)\n", output.string().c_str());
    return print_checks(name, checks) ? 0 : 1;
  }
  std::string names;
  for (const auto& v : registry()) names += (names.empty() ? "" : ", ") + v.name;
  throw Error("no validation named '" + name + "'; available: " + names);
}

}  // namespace sphase::validation
