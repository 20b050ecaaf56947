#include "sphase/validation_cases/surface_tension.hpp"

#include <algorithm>
#include <array>
#include <map>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "sphase/diagnostics/interface_contour.hpp"
#include "sphase/diagnostics/interface_summary.hpp"
#include "sphase/engine/dispatch.hpp"
#include "sphase/io/atomic_file.hpp"
#include "sphase/io/case_config.hpp"
#include "sphase/run/runner.hpp"
#include "sphase/validation_cases/mass_by_id.hpp"
#include "sphase/validation_cases/tables.hpp"

namespace sphase::validation {

namespace fs = std::filesystem;

std::vector<Check> square_droplet(const std::string& case_name, const fs::path& output, const std::vector<std::string>& sets,
                                  double dp_tolerance) {
  const io::LoadedCase lc = io::load_case(io::resolve_case(case_name), sets);
  const SimulationConfig& cfg = lc.config;
  SPHASE_REQUIRE(cfg.has_surface_tension() && cfg.phases.size() == 2 && cfg.regions.size() == 2 &&
                     cfg.regions[1].shape == RegionConfig::Shape::Box,
                 "the droplet validation expects a case with surface tension, an ambient region and a square (cube) box");
  const RegionConfig& sq = cfg.regions[1];
  const int drop = sq.phase;
  const double a = sq.max[0] - sq.min[0];
  const double sigma = cfg.surface_tension.front().coefficient;
  // The circle (sphere) of the square's (cube's) area (volume): 2-D Δp = σ/R, R = a/√π;
  // 3-D Δp = 2σ/R, R = a (3/(4π))^(1/3) (paper eq. 42, METHOD.md reading).
  const double R = cfg.dim == 2 ? a / std::sqrt(pi) : a * std::cbrt(3 / (4 * pi));
  const double dp_ref = (cfg.dim == 2 ? 1 : 2) * sigma / R;
  return dispatch(cfg, [&]<int D, class K>() -> std::vector<Check> {
    {
      CaseSolver<D, K> s(cfg, cases::fill_fluid<D>(cfg), cases::fill_walls<D>(cfg));
      struct Row { double t, dp, circularity, max_speed, kinetic_energy, area; };
      std::vector<Row> rows;
      auto measure = [&](const CaseSolver<D, K>& sv) {
        const auto m = summarise_interface(sv.fluid(), sv.fluid_cells(), sv.kernel(), sv.box(), 2, sv.kernel().support(),
                                           0.5 * cfg.dx);
        const auto g = summarise(sv.fluid(), sv.eos());
        rows.push_back({sv.time(), m.pressure_jump, m.circularity, g.max_speed, g.kinetic_energy,
                        m.phases[static_cast<std::size_t>(drop)].volume});
      };
      RunOptions opt{output, false, true, lc.resolved_toml};
      Runner<D, K> runner(s, opt);
      const RunResult rr = runner.run(measure);
      // The jump at steady state: the mean over the outputs of the last quarter of the run.
      double dp = 0, n = 0;
      for (const Row& r : rows)
        if (r.t >= 0.75 * cfg.t_end - 1e-9) { dp += r.dp; n += 1; }
      dp /= n;
      double u_t1 = -1;
      for (const Row& r : rows)
        if (std::abs(r.t - 1) < 1e-9) u_t1 = r.max_speed;
      io::write_file_atomic(output / "droplet_series.csv", [&](std::ostream& os) {
        os << "time,pressure_jump,pressure_jump_reference,circularity,max_speed,kinetic_energy,drop_area\n";
        char buf[256];
        for (const Row& r : rows) {
          std::snprintf(buf, sizeof buf, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", r.t, r.dp, dp_ref, r.circularity,
                        r.max_speed, r.kinetic_energy, r.area);
          os << buf;
        }
      });
      io::write_file_atomic(output / "droplet_particles.csv", [&](std::ostream& os) {
        os << "r,pressure,phase,speed\n";  // r: distance from the drop's centroid
        const auto& f = s.fluid();
        const auto m = summarise_interface(f, s.fluid_cells(), s.kernel(), s.box(), 2, s.kernel().support(), 0.5 * cfg.dx);
        const Vec<D> c = m.phases[static_cast<std::size_t>(drop)].centroid;
        char buf[160];
        for (std::size_t i = 0; i < f.size(); ++i) {
          std::snprintf(buf, sizeof buf, "%.8g,%.10g,%d,%.6g\n", norm(s.box().min_image(f.x[i] - c)), f.p[i], f.phase[i],
                        norm(f.v[i]));
          os << buf;
        }
      });
      const fs::path py = fs::path(SPHASE_SOURCE_DIR) / "validation" / "plots" / "square_droplet.py";
      const std::string cmd = std::string(SPHASE_PYTHON) + " \"" + py.string() + "\" \"" + output.string() + "\"";
      if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "sphase: warning: plotting failed (%s)\n", cmd.c_str());
      else std::printf("sphase: plot written to %s\n", (output / "square_droplet.png").string().c_str());
      const Row& last = rows.back();
      char shape[48] = "";
      if (D == 2) std::snprintf(shape, sizeof shape, ", circularity %.5f", last.circularity);
      std::printf("%s: %zu particles (dx = %.5g), Laplace jump %.6g (R = %.6g); final dp = %.6g%s, "
                  "max |u| = %.4g at t = %.4g, %.4g at t = 1, kinetic energy %.4g; %.3g fluid particle-steps/s\n",
                  case_name.c_str(), s.fluid().size(), cfg.dx, dp_ref, R, last.dp, shape, last.max_speed, last.t,
                  u_t1, last.kinetic_energy, rr.particle_steps_per_second);
      std::vector<Check> checks{{"pressure_jump_last_quarter_mean", dp, dp_ref, dp_tolerance, true}};
      if (D == 2) checks.push_back({"circularity_final", last.circularity, 1.0, 0.01, true});
      return checks;
    }
  });
}

namespace {

// Columns of a CSV file with a header line, by name.
std::vector<std::vector<double>> read_columns(const fs::path& file, const std::vector<std::string>& names) {
  std::ifstream in(file);
  SPHASE_REQUIRE(in, "cannot read " << file.string());
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::size_t a = 0, b; a <= line.size(); a = b + 1) {
    b = line.find(',', a);
    if (b == std::string::npos) b = line.size();
    header.push_back(line.substr(a, b - a));
  }
  std::vector<std::size_t> idx;
  for (const auto& n : names) {
    std::size_t k = 0;
    while (k < header.size() && header[k] != n) ++k;
    SPHASE_REQUIRE(k < header.size(), "no column '" << n << "' in " << file.string());
    idx.push_back(k);
  }
  std::vector<std::vector<double>> cols(names.size());
  while (std::getline(in, line)) {
    std::vector<double> v;
    for (std::size_t a = 0, b; a <= line.size(); a = b + 1) {
      b = line.find(',', a);
      if (b == std::string::npos) b = line.size();
      v.push_back(std::atof(line.substr(a, b - a).c_str()));
    }
    for (std::size_t c = 0; c < idx.size(); ++c) cols[c].push_back(idx[c] < v.size() ? v[idx[c]] : NAN);
  }
  return cols;
}

struct Extremum { double value, time; };
Extremum extremum(const std::vector<double>& t, const std::vector<double>& v, bool minimum, double from) {
  Extremum e{minimum ? 1e300 : -1e300, 0};
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= from && (minimum ? v[k] < e.value : v[k] > e.value)) e = {v[k], t[k]};
  return e;
}


}  // namespace

std::vector<Check> rising_bubble_paper(const std::string& case_name, const fs::path& output,
                                       const std::vector<std::string>& sets) {
  const io::LoadedCase lc = io::load_case(io::resolve_case(case_name), sets);
  const SimulationConfig& cfg = lc.config;
  SPHASE_REQUIRE(cfg.dim == 2 && cfg.phases.size() == 2, "the rising-bubble validation expects a 2-D case of two phases");
  const std::size_t gas = static_cast<std::size_t>(cfg.regions.back().phase), liquid = 1 - gas;  // the bubble: the last region
  const std::string gas_name = cfg.phases[gas].name;
  struct Outcome {
    RunResult rr;
    std::vector<double> m0, m1;
    double t_end = 0, volume_ratio = 0, eos_ratio = 0, p0 = 0, p1 = 0;
  };
  const Outcome o = dispatch(cfg, [&]<int D, class K>() -> Outcome {
    CaseSolver<D, K> s(cfg, cases::fill_fluid<D>(cfg), cases::fill_walls<D>(cfg));
    Outcome out;
    out.m0 = phase_mass_by_id(s.fluid(), cfg.phases.size());
    RunOptions opt{output, false, true, lc.resolved_toml};
    Runner<D, K> runner(s, opt);
    out.rr = runner.run();
    out.m1 = phase_mass_by_id(s.fluid(), cfg.phases.size());
    out.t_end = s.time();
    // The gas's volume against its equation of state: V1/V0 = ρ(p0)/ρ(p1) with the mean interior
    // pressure of the bubble at the start and at the end. Each particle's pressure comes from its
    // own density, so this is a consistency check of the gas state: it fails when the gas near
    // the interface is compressed apart from its interior (as the sharpness force at ε = 0.1
    // does), not a test of the expansion physics against an outside reference.
    const auto d = read_columns(output / "diagnostics.csv", {"volume_" + gas_name, "interior_pressure_" + gas_name});
    out.p0 = d[1].front();
    out.p1 = d[1].back();
    out.volume_ratio = d[0].back() / d[0].front();
    const TaitEos& e = s.eos()[gas];
    out.eos_ratio = e.density(out.p0) / e.density(out.p1);
    return out;
  });
  const auto d = read_columns(output / "diagnostics.csv",
                              {"time", "centroid_y_" + gas_name, "velocity_y_" + gas_name, "circularity", "mixed_fraction"});
  std::printf("%s: %zu fluid particles (dx = %.5g), %.3g fluid particle-steps/s, %ld steps, %.3g s; bubble phase '%s'\n",
              case_name.c_str(), o.rr.fluid_particles, cfg.dx, o.rr.particle_steps_per_second, o.rr.steps, o.rr.wall_seconds,
              gas_name.c_str());
  std::printf("%s: t, centroid y, rise velocity, circularity, mixed fraction:", case_name.c_str());
  for (double t = 0; t <= cfg.t_end + 1e-9; t += 1) {
    std::size_t k = 0;
    while (k + 1 < d[0].size() && d[0][k] < t - 1e-9) ++k;
    std::printf(" (%.3g, %.4f, %.4f, %.4f, %.4f)", d[0][k], d[1][k], d[2][k], d[3][k], d[4][k]);
  }
  std::printf("\n%s: gas volume ratio %.5f, from its equation of state %.5f (interior pressure %.5g -> %.5g)\n", case_name.c_str(),
              o.volume_ratio, o.eos_ratio, o.p0, o.p1);
  const fs::path py = fs::path(SPHASE_SOURCE_DIR) / "validation" / "plots" / "rising_bubble_paper.py";
  const std::string cmd = std::string(SPHASE_PYTHON) + " \"" + py.string() + "\" \"" + output.string() + "\" " + gas_name;
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "sphase: warning: plotting failed (%s)\n", cmd.c_str());
  else std::printf("sphase: plot written to %s\n", (output / "rising_bubble_paper.png").string().c_str());
  return {{"reached_end_time", o.t_end, cfg.t_end, 1e-9, true},
          {"liquid_mass_change", o.m1[liquid] - o.m0[liquid], 0.0, 0.0, false},
          {"gas_mass_change", o.m1[gas] - o.m0[gas], 0.0, 0.0, false},
          {"gas_volume_ratio_vs_eos", o.volume_ratio, o.eos_ratio, 0.01, true}};
}


std::vector<Check> hysing_case1(const std::string& case_name, const fs::path& output, const std::vector<std::string>& sets) {
  const io::LoadedCase lc = io::load_case(io::resolve_case(case_name), sets);
  const SimulationConfig& cfg = lc.config;
  SPHASE_REQUIRE(cfg.dim == 2 && cfg.phases.size() == 2, "the Hysing validation expects a 2-D case of two phases");
  const std::string gas = cfg.phases[static_cast<std::size_t>(cfg.regions.back().phase)].name;  // the bubble
  const int gas_phase = cfg.regions.back().phase;
  // The final shape: the colour-0.5 contour of the bubble at the end, and the distance from each
  // point of the reference shape (MooNMD at t = 3) to it.
  std::vector<Segment2> final_contour;
  const RunResult rr = dispatch(cfg, [&]<int D, class K>() -> RunResult {
    CaseSolver<D, K> s(cfg, cases::fill_fluid<D>(cfg), cases::fill_walls<D>(cfg));
    RunOptions opt{output, false, true, lc.resolved_toml};
    Runner<D, K> runner(s, opt);
    const RunResult r = runner.run();
    if constexpr (D == 2) final_contour = colour_contour(s.fluid(), s.fluid_cells(), s.kernel(), gas_phase, s.box(), 0.5 * cfg.dx);
    return r;
  });
  const auto ours = read_columns(output / "diagnostics.csv", {"time", "circularity", "centroid_y_" + gas, "velocity_y_" + gas});
  const fs::path ref_file = fs::path(SPHASE_SOURCE_DIR) / "validation" / "reference" / "hysing2009_case1_moonmd_l4.txt";
  std::ifstream in(ref_file);
  SPHASE_REQUIRE(in, "cannot read reference " << ref_file.string());
  std::vector<double> rt, rc, ry, rv;
  for (double t, z, c, y, v; in >> t >> z >> c >> y >> v;) { rt.push_back(t); rc.push_back(c); ry.push_back(y); rv.push_back(v); }
  const double dt0 = 0.05;  // the circularity of the first instants is that of the lattice disc
  const Extremum c_min = extremum(ours[0], ours[1], true, dt0), c_ref = extremum(rt, rc, true, dt0);
  const Extremum v_max = extremum(ours[0], ours[3], false, 0), v_ref = extremum(rt, rv, false, 0);
  const double y_end = ours[2].back(), y_ref = ry.back();
  std::printf("%s: %zu fluid particles (dx = %.5g), %.3g fluid particle-steps/s, %ld steps, %.3g s; bubble phase '%s'\n",
              case_name.c_str(), rr.fluid_particles, cfg.dx, rr.particle_steps_per_second, rr.steps, rr.wall_seconds, gas.c_str());
  // The gas's mean velocity carries the bubble's acoustic oscillation (weak compressibility; a
  // few per cent of the rise velocity, diagnostics every 0.01): its maximum is also given after
  // a centred moving average over 0.1, reported beside the check, which takes the raw series.
  std::vector<double> v_avg(ours[3].size(), 0);
  for (std::size_t k = 0; k < ours[0].size(); ++k) {
    double sum = 0;
    int n = 0;
    for (std::size_t j = 0; j < ours[0].size(); ++j)
      if (std::abs(ours[0][j] - ours[0][k]) <= 0.05 + 1e-9) { sum += ours[3][j]; ++n; }
    v_avg[k] = sum / n;
  }
  const Extremum v_max_avg = extremum(ours[0], v_avg, false, 0);
  std::printf("%s: min circularity %.4f at t = %.3g (reference %.4f at %.3g); max rise velocity %.4f at t = %.3g (reference %.4f at "
              "%.3g), averaged over 0.1: %.4f at t = %.3g; centroid y at t = %.3g: %.4f (reference %.4f)\n",
              case_name.c_str(), c_min.value, c_min.time, c_ref.value, c_ref.time, v_max.value, v_max.time, v_ref.value, v_ref.time,
              v_max_avg.value, v_max_avg.time, ours[0].back(), y_end, y_ref);
  {
    const fs::path shape_file = fs::path(SPHASE_SOURCE_DIR) / "validation" / "reference" / "hysing2009_case1_shape_moonmd_l4.txt";
    std::ifstream sin(shape_file);
    SPHASE_REQUIRE(sin, "cannot read reference " << shape_file.string());
    double sum = 0, mx = 0;
    long n = 0;
    for (double x, y; sin >> x >> y; ++n) {
      const double dist = distance_to_segments(Vec<2>{{x, y}}, final_contour);
      sum += dist;
      mx = std::max(mx, dist);
    }
    SPHASE_REQUIRE(n > 0 && !final_contour.empty(), "no final shape to compare (reference points " << n << ")");
    std::printf("%s: final shape (t = %.3g) against the reference's: mean distance %.4f (%.2f dx), max %.4f (%.2f dx), over %ld "
                "reference points (reported)\n",
                case_name.c_str(), ours[0].back(), sum / n, sum / n / cfg.dx, mx, mx / cfg.dx, n);
  }
  const fs::path py = fs::path(SPHASE_SOURCE_DIR) / "validation" / "plots" / "hysing_case1.py";
  const std::string cmd = std::string(SPHASE_PYTHON) + " \"" + py.string() + "\" \"" + output.string() + "\" " + gas;
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "sphase: warning: plotting failed (%s)\n", cmd.c_str());
  else std::printf("sphase: plot written to %s\n", (output / "hysing_case1.png").string().c_str());
  return {{"min_circularity", c_min.value, c_ref.value, 0.02, true},
          {"time_of_min_circularity", c_min.time, c_ref.time, 0.05, true},
          {"max_rise_velocity", v_max.value, v_ref.value, 0.02, true},
          {"time_of_max_rise_velocity", v_max.time, v_ref.time, 0.05, true},
          {"centroid_y_at_end", y_end, y_ref, 0.02, true}};
}

std::vector<Check> hysing_case2(const std::string& case_name, const fs::path& output, const std::vector<std::string>& sets) {
  const io::LoadedCase lc = io::load_case(io::resolve_case(case_name), sets);
  const SimulationConfig& cfg = lc.config;
  SPHASE_REQUIRE(cfg.dim == 2 && cfg.phases.size() == 2, "the Hysing validation expects a 2-D case of two phases");
  const std::string gas = cfg.phases[static_cast<std::size_t>(cfg.regions.back().phase)].name;  // the bubble
  const RunResult rr = dispatch(cfg, [&]<int D, class K>() -> RunResult {
    CaseSolver<D, K> s(cfg, cases::fill_fluid<D>(cfg), cases::fill_walls<D>(cfg));
    RunOptions opt{output, false, true, lc.resolved_toml};
    Runner<D, K> runner(s, opt);
    return runner.run();
  });
  const auto ours = read_columns(output / "diagnostics.csv", {"time", "circularity", "centroid_y_" + gas, "velocity_y_" + gas});
  const fs::path ref_file = fs::path(SPHASE_SOURCE_DIR) / "validation" / "reference" / "hysing2009_case2_moonmd_l4.txt";
  std::ifstream in(ref_file);
  SPHASE_REQUIRE(in, "cannot read reference " << ref_file.string());
  std::vector<double> rt, rc, ry, rv;
  for (double t, z, c, y, v; in >> t >> z >> c >> y >> v;) { rt.push_back(t); rc.push_back(c); ry.push_back(y); rv.push_back(v); }
  const std::vector<double>& t = ours[0];
  SPHASE_REQUIRE(t.size() > 20, "too few diagnostics rows (" << t.size() << ")");
  // Rise velocity: the centroid's centred difference over a window T, (y_c(t + T/2) − y_c(t − T/2)) / T,
  // the same for the reference's centroid series. The weakly compressible liquid rings in the
  // tank's lowest acoustic mode (walls below and above: period 2 L / c, L the domain's height,
  // 0.29 here), which rocks the bubble by about 1 % of its rise velocity; the reference's
  // velocity is nearly flat around its maximum (0.2480-0.2501 over t = 0.65-0.85), so that 1 %
  // moves the maximum anywhere in that range. A window of one acoustic period removes the mode;
  // the 0.1 window is reported beside it.
  int up_axis = 1;
  for (int d = 0; d < cfg.dim; ++d)
    if (cfg.gravity[static_cast<std::size_t>(d)] != 0) up_axis = d;
  const double acoustic_period =
      2 * (cfg.domain_max[static_cast<std::size_t>(up_axis)] - cfg.domain_min[static_cast<std::size_t>(up_axis)]) / cfg.sound_speed;
  const double first_window = 1.0;  // the reference's first maximum is at 0.73, its minimum after it at 1.45
  struct Windowed {
    std::vector<double> t, v;
  };
  auto windowed = [&](const std::vector<double>& tt, const std::vector<double>& y, double window) {
    Windowed w;
    const double half = window / 2;
    for (double at = tt.front() + half; at + half <= tt.back() + 1e-12; at += 0.005) {
      w.t.push_back(at);
      w.v.push_back((interpolate(tt, y, at + half) - interpolate(tt, y, at - half)) / window);
    }
    return w;
  };
  auto first_max = [&](const std::vector<double>& x, const std::vector<double>& y) {
    Extremum e{-1e300, 0};
    for (std::size_t k = 0; k < x.size(); ++k)
      if (x[k] <= first_window && y[k] > e.value) e = {y[k], x[k]};
    return e;
  };
  const Windowed ours_w = windowed(t, ours[2], acoustic_period), ref_w = windowed(rt, ry, acoustic_period);
  const Windowed ours_s = windowed(t, ours[2], 0.1), ref_s = windowed(rt, ry, 0.1);
  const Extremum v_max = first_max(ours_w.t, ours_w.v), v_ref = first_max(ref_w.t, ref_w.v);
  const Extremum v_short = first_max(ours_s.t, ours_s.v), v_short_ref = first_max(ref_s.t, ref_s.v);
  const Extremum v_raw = first_max(t, ours[3]);
  std::printf("%s: %zu fluid particles (dx = %.5g), %.3g fluid particle-steps/s, %ld steps, %.3g s; bubble phase '%s'\n",
              case_name.c_str(), rr.fluid_particles, cfg.dx, rr.particle_steps_per_second, rr.steps, rr.wall_seconds, gas.c_str());
  std::printf("%s: first max of the rise velocity (d y_c/dt over the acoustic period 2 L/c = %.4g, t <= %.3g) %.4f at t = %.3g "
              "(reference, the same window: %.4f at %.3g)\n",
              case_name.c_str(), acoustic_period, first_window, v_max.value, v_max.time, v_ref.value, v_ref.time);
  std::printf("%s: over 0.1 instead: %.4f at t = %.3g (reference %.4f at %.3g); the gas particles' mean velocity peaks at %.4f "
              "(t = %.3g) (reported)\n",
              case_name.c_str(), v_short.value, v_short.time, v_short_ref.value, v_short_ref.time, v_raw.value, v_raw.time);
  std::vector<Check> checks{{"first_max_rise_velocity", v_max.value, v_ref.value, 0.03, true},
                            {"time_of_first_max_rise_velocity", v_max.time, v_ref.time, 0.05, true}};
  for (double at : {0.5, 1.0, 1.5, 2.0, 2.5, 3.0})
    if (at <= t.back() + 1e-9)
      std::printf("%s: t = %.2f: circularity %.4f (reference %.4f), centroid y %.4f (%.4f), rise velocity %.4f (%.4f)\n",
                  case_name.c_str(), at, interpolate(t, ours[1], at), interpolate(rt, rc, at), interpolate(t, ours[2], at), interpolate(rt, ry, at),
                  at + 0.05 <= t.back() ? interpolate(ours_s.t, ours_s.v, at) : std::nan(""), interpolate(rt, rv, at));
  if (t.back() >= 1.25 - 1e-9) checks.push_back({"circularity_at_t1.25", interpolate(t, ours[1], 1.25), interpolate(rt, rc, 1.25), 0.03, true});
  if (t.back() >= 3 - 1e-9) checks.push_back({"centroid_y_at_t3", interpolate(t, ours[2], 3.0), interpolate(rt, ry, 3.0), 0.03, true});
  const fs::path py = fs::path(SPHASE_SOURCE_DIR) / "validation" / "plots" / "hysing_case2.py";
  const std::string cmd = std::string(SPHASE_PYTHON) + " \"" + py.string() + "\" \"" + output.string() + "\" " + gas;
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "sphase: warning: plotting failed (%s)\n", cmd.c_str());
  else std::printf("sphase: plot written to %s\n", (output / "hysing_case2.png").string().c_str());
  return checks;
}

std::vector<Check> oscillating_drop(const std::string& case_name, const fs::path& output, const std::vector<std::string>& sets) {
  const io::LoadedCase lc = io::load_case(io::resolve_case(case_name), sets);
  SimulationConfig cfg = lc.config;
  SPHASE_REQUIRE(cfg.dim == 2 && cfg.phases.size() == 2 && cfg.regions.size() == 2 && cfg.has_surface_tension() &&
                     std::all_of(cfg.gravity.begin(), cfg.gravity.end(), [](Real g) { return g == 0; }),
                 "the drop-oscillation validation expects a 2-D case of two phases, an ambient and a drop region, surface tension "
                 "and no gravity");
  const fs::path ref_file = fs::path(SPHASE_SOURCE_DIR) / "validation" / "reference" / "oscillating_drop_linear_theory.txt";
  std::map<std::string, double> par = read_reference_parameters(ref_file);
  const int drop = cfg.regions[1].phase, ambient = cfg.regions[0].phase;
  const double R = par["R"];
  auto same = [](double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(b)); };
  SPHASE_REQUIRE(same(par["sigma"], cfg.surface_tension.front().coefficient) &&
                     same(par["rho_i"], cfg.phases[static_cast<std::size_t>(drop)].density) &&
                     same(par["rho_o"], cfg.phases[static_cast<std::size_t>(ambient)].density) &&
                     same(par["mu_i"], cfg.phases[static_cast<std::size_t>(drop)].viscosity) &&
                     same(par["mu_o"], cfg.phases[static_cast<std::size_t>(ambient)].viscosity) && par["n"] == 2,
                 "the case's drop is not that of " << ref_file.filename().string()
                     << ": regenerate it with validation/oscillating_drop_linear_theory.py --reference");
  const double omega = par["omega"], beta = par["beta"];
  // The amplitude of the mode cos 2θ about the drop's centroid: for r = R (1 + ε cos 2θ),
  // Σ_drop V (Δx² − Δy²) = ∫ r² cos 2θ dA = π R⁴ ε (to first order in ε), every 0.005.
  cfg.output_interval = 0.005;
  cfg.write_vtk = false;
  std::vector<std::array<double, 2>> series;
  const RunResult rr = dispatch(cfg, [&]<int D, class K>() -> RunResult {
    if constexpr (D != 2) {
      throw Error("the drop-oscillation validation is 2-D");
    } else {
      CaseSolver<D, K> s(cfg, cases::fill_fluid<D>(cfg), cases::fill_walls<D>(cfg));
      RunOptions opt{output, false, true, lc.resolved_toml};
      Runner<D, K> runner(s, opt);
      return runner.run([&](const CaseSolver<D, K>& sv) {
        const auto& f = sv.fluid();
        double cx = 0, cy = 0, n = 0;
        for (std::size_t i = 0; i < f.size(); ++i)
          if (f.phase[i] == drop) { cx += f.x[i][0]; cy += f.x[i][1]; n += 1; }
        cx /= n;
        cy /= n;
        double m2 = 0;
        for (std::size_t i = 0; i < f.size(); ++i)
          if (f.phase[i] == drop) {
            const double dx = f.x[i][0] - cx, dy = f.x[i][1] - cy;
            m2 += f.vol[i] * (dx * dx - dy * dy);
          }
        series.push_back({sv.time(), m2 / (pi * R * R * R * R)});
      });
    }
  });
  // Zero crossings (linear interpolation) after the first 0.05, and the largest |ε| between two
  // successive crossings (parabola through the three samples about it).
  std::vector<double> zeros;
  for (std::size_t k = 1; k < series.size(); ++k) {
    const auto& [t0, e0] = series[k - 1];
    const auto& [t1, e1] = series[k];
    if (t0 >= 0.05 && e0 != 0 && (e0 < 0) != (e1 < 0)) zeros.push_back(t0 + (t1 - t0) * e0 / (e0 - e1));
  }
  SPHASE_REQUIRE(zeros.size() >= 4, "only " << zeros.size() << " zero crossings of the mode's amplitude: the run is too short");
  std::vector<std::array<double, 2>> peaks;  // (t, ln |ε|)
  for (std::size_t z = 0; z + 1 < zeros.size(); ++z) {
    std::size_t best = 0;
    double emax = -1;
    for (std::size_t k = 1; k + 1 < series.size(); ++k)
      if (series[k][0] > zeros[z] && series[k][0] < zeros[z + 1] && std::abs(series[k][1]) > emax) { emax = std::abs(series[k][1]); best = k; }
    if (best == 0) continue;
    const double ym = std::abs(series[best - 1][1]), y0 = std::abs(series[best][1]), yp = std::abs(series[best + 1][1]);
    const double h = series[best + 1][0] - series[best][0];
    const double den = ym - 2 * y0 + yp;
    const double shift = den != 0 ? 0.5 * (ym - yp) / den : 0;
    peaks.push_back({series[best][0] + shift * h, std::log(y0 - 0.25 * (ym - yp) * shift)});
  }
  auto slope = [](const std::vector<std::array<double, 2>>& xy) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = static_cast<double>(xy.size());
    for (const auto& [x, y] : xy) { sx += x; sy += y; sxx += x * x; sxy += x * y; }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
  };
  std::vector<std::array<double, 2>> zk;
  for (std::size_t k = 0; k < zeros.size(); ++k) zk.push_back({static_cast<double>(k), zeros[k]});
  const double period = 2 * slope(zk);
  const double decay = -slope(peaks);
  std::vector<std::vector<double>> rows, ref;
  const double e0 = series.front()[1];
  for (const auto& [t, e] : series) {
    rows.push_back({t, e});
    ref.push_back({t, e0 * std::exp(-beta * t) * std::cos(omega * t)});
  }
  write_csv(output / "series.csv", "t,amplitude", rows);
  write_csv(output / "series_reference.csv", "t,amplitude", ref);
  io::write_file_atomic(output / "series_meta.csv", [&](std::ostream& os) {
    os << "key,value\ntitle,\"Drop oscillation n = 2: amplitude vs viscous linear theory eps0 exp(-beta t) cos(omega t)\"\n";
  });
  std::printf("%s: %zu fluid particles (dx = %.5g), %ld steps, %.3g s; %zu zero crossings, %zu peaks; amplitude at t = 0: %.4f "
              "(the lattice's sampling of 0.05); theory: period %.4f (inviscid %.4f), decay rate %.4f\n",
              case_name.c_str(), rr.fluid_particles, cfg.dx, rr.steps, rr.wall_seconds, zeros.size(), peaks.size(), e0,
              2 * pi / omega, 2 * pi / par["omega_inviscid"], beta);
  const fs::path py = fs::path(SPHASE_SOURCE_DIR) / "validation" / "plots" / "timeseries.py";
  const std::string cmd = std::string(SPHASE_PYTHON) + " \"" + py.string() + "\" \"" + output.string() + "\"";
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "sphase: warning: plotting failed (%s)\n", cmd.c_str());
  else std::printf("sphase: plot written to %s\n", (output / "timeseries.png").string().c_str());
  return {{"period", period, 2 * pi / omega, 0.02, true}, {"decay_rate", decay, beta, 0.10, true}};
}

}  // namespace sphase::validation
