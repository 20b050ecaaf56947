// Heat transfer: the Cleary-Monaghan conduction term (paper eq. 19) on hand-placed particles
// against hand-computed values, conservation of the total heat in an adiabatic box, the wall
// conditions, the Boussinesq body force, and the thermal time-step limit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sphase/cases/lattice_fill.hpp"
#include "sphase/diagnostics/global_summary.hpp"
#include "sphase/diagnostics/wall_heat_flux.hpp"
#include "sphase/engine/solver.hpp"
#include "sphase/kernels/kernels.hpp"
#include "wcsph_test_support.hpp"

using namespace sphase;
using namespace sphase::test_support;

namespace {

// Two materials in an open box (no walls), heat transfer on, particles still.
SimulationConfig two_material_config(double dx) {
  SimulationConfig c = two_phase_open_box(dx);
  c.phases = {{"a", 1000, 0, 7, 2.0, 3.0, 0}, {"b", 2000, 0, 7, 6.0, 1.5, 0}};
  c.heat.enabled = true;
  c.heat.conduction_only = true;
  return c;
}

// Σ m H in particle-id order (independent of the storage order).
double total_heat(const FluidSet<2>& f) {
  std::vector<double> q(f.size());
  for (std::size_t i = 0; i < f.size(); ++i) q[static_cast<std::size_t>(f.id[i])] = f.mass[i] * f.H[i];
  double s = 0;
  for (double v : q) s += v;
  return s;
}

}  // namespace

TEST(ConductionClearyMonaghan1999, HarmonicMeanConductivity) {
  EXPECT_DOUBLE_EQ(ConductionClearyMonaghan1999::pair_conductivity(1, 3), 2 * 1 * 3 / 4.0);
  EXPECT_DOUBLE_EQ(ConductionClearyMonaghan1999::pair_conductivity(2, 2), 2);
  EXPECT_EQ(ConductionClearyMonaghan1999::pair_conductivity(0, 0), 0);
  EXPECT_EQ(ConductionClearyMonaghan1999::pair_conductivity(0, 5), 0);  // an insulator blocks the pair
}

TEST(ConductionClearyMonaghan1999, TwoParticlesOfTwoMaterialsByHand) {
  // Particle a (k = 2, c = 3, rho0 = 1000) at T = 1, particle b (k = 6, c = 1.5, rho0 = 2000)
  // at T = 0.25, 0.08 apart; summation density, no walls.
  const double dx = 0.1, h = 1.5 * dx, r = 0.08;
  SimulationConfig c = two_material_config(dx);
  cases::FluidLattice<2> fl;
  fl.x = {Vec<2>{{0.5, 0.5}}, Vec<2>{{0.5 + 0.064, 0.5 + 0.048}}};
  fl.phase = {0, 1};
  fl.temperature = {1.0, 0.25};
  CaseSolver<2, WendlandC2<2>> s(c, fl, {});
  const auto& f = s.fluid();
  const int a = f.id[0] == 0 ? 0 : 1, b = 1 - a;
  // Volumes: 1/sigma times the lattice normalisation s0 = sum over the lattice of W dx^2.
  double s0 = 0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) s0 += w2(dx * std::hypot(i, j), h) * dx * dx;
  EXPECT_NEAR(s0, 1.0051, 5e-5);  // Wendland C2 at h = 1.5 dx
  EXPECT_NEAR(lattice_kernel_sum<2>(WendlandC2<2>(h), dx), s0, 1e-14);
  const double sigma = w2(0, h) + w2(r, h), V = 1 / sigma;
  const double eta2 = 1e-4 * h * h;
  const double kbar = 2 * 2.0 * 6.0 / (2.0 + 6.0);  // 3
  // m_a c_a dT_a/dt = 2 kbar (s0 V_a)(s0 V_b) (T_a - T_b) r dW/dr / (r^2 + eta^2)   (eq. 19 times m_a c_a)
  const double q_a = 2 * kbar * (s0 * V) * (s0 * V) * (1.0 - 0.25) * r * dw2(r, h) / (r * r + eta2);
  EXPECT_LT(q_a, 0);  // the hotter particle loses heat
  EXPECT_NEAR(f.mass[a] * f.dHdt[a], q_a, 1e-12 * std::abs(q_a));
  EXPECT_NEAR(f.mass[b] * f.dHdt[b], -q_a, 1e-12 * std::abs(q_a));
  // In the paper's form: dT_a/dt = 4/(rho_a c_a) k_a k_b/(k_a + k_b) T_ab r dW/dr/(r^2+eta^2) V_b.
  const double dTdt_a = 4 / (f.rho[a] * 3.0) * (2.0 * 6.0 / 8.0) * 0.75 * r * dw2(r, h) / (r * r + eta2) * V * s0 * s0;
  EXPECT_NEAR(f.dHdt[a] / 3.0, dTdt_a, 1e-12 * std::abs(dTdt_a));
  // One step: H = c T kicked, T = H / c.
  const double dt = s.dt();
  EXPECT_NEAR(dt, c.thermal_factor * h * h * (2000 * 1.5 / 6.0), 1e-15);  // min rho c / k over phases: b's 500
  s.step();
  EXPECT_NEAR(f.T[a], f.H[a] / 3.0, 1e-15);
  EXPECT_LT(f.T[a], 1.0);
  EXPECT_GT(f.T[b], 0.25);
}

TEST(ConductionClearyMonaghan1999, FixedTemperatureWallPairByHand) {
  // One fluid particle next to one wall particle of a fixed-temperature side (x_min, T = 2).
  const double dx = 0.1, h = 1.5 * dx;
  SimulationConfig c = two_material_config(dx);
  c.phases.resize(1);
  c.boundary[0] = {BoundaryKind::NoSlip, BoundaryKind::Open};
  c.heat.walls[0][0] = {ThermalWallConfig::Kind::Temperature, "2", 0, ""};
  cases::FluidLattice<2> fl;
  fl.x = {Vec<2>{{0.05, 0.5}}};
  fl.phase = {0};
  fl.temperature = {0.5};
  cases::WallLattice<2> wl;
  wl.x = {Vec<2>{{-0.05, 0.5}}};
  wl.no_slip = {1};
  wl.thermal_side = {0};
  CaseSolver<2, WendlandC2<2>> s(c, fl, wl);
  const auto& f = s.fluid();
  const double r = 0.1, eta2 = 1e-4 * h * h;
  const double sigma = w2(0, h) + w2(r, h), V = 1 / sigma;
  // The wall particle has the lattice volume of the summation form, 1 / sigma_lattice.
  double sigma_lattice = 0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) sigma_lattice += w2(dx * std::hypot(i, j), h);
  const double Vw = 1 / sigma_lattice;
  // The wall particle's mirror image in the wall x = 0 is the fluid particle itself, so its
  // temperature is the odd continuation 2 T_s - T_fluid = 2 * 2 - 0.5.
  EXPECT_DOUBLE_EQ(s.walls().T[0], 3.5);
  const double s0 = sigma_lattice * dx * dx;  // the conduction term's lattice normalisation of V
  const double q = 2 * 2.0 * (s0 * V) * (s0 * Vw) * (0.5 - 3.5) * r * dw2(r, h) / (r * r + eta2);
  EXPECT_GT(q, 0);  // the hot wall heats the particle
  EXPECT_NEAR(f.mass[0] * f.dHdt[0], q, 1e-12 * q);
}

TEST(ConductionClearyMonaghan1999Corrected, LinearTemperatureOffTheLatticeGivesNoHeat) {
  // One material (k = 2, c = 3, water's density), a 15 × 15 lattice, no walls, a flow case (the
  // corrected term joins the force pass). T = 1 + 2x − 3y is linear, so ∇²T = 0.
  //  - On the lattice the correction's residual R vanishes: both terms give the centre
  //    particle the same rate, 0 to round-off.
  //  - With every particle moved at random by up to 0.2 dx, the uncorrected sum gives the
  //    centre particle a heat rate of order k |∇T| × 0.2 dx / dx² (a source of first order in
  //    the displacement); the corrected one gives 0 to round-off.
  //  - T = x² + y² (∇²T = 4) on the lattice: both give dT/dt = a ∇²T times the lattice sum
  //    s0 × 0.9974 = 1.0025 (to 0.5 %).
  const double dx = 0.05, k = 2, cap = 3, rho0 = 1000, a = k / (rho0 * cap);
  const int m = 15, mid = 7;
  auto centre_rate = [&](bool corrected, double jitter, int field) {
    SimulationConfig c = two_phase_open_box(dx);
    c.phases = {{"a", rho0, 1e-3, 7, k, cap, 0}};
    c.heat.enabled = true;
    c.heat.conduction = corrected ? HeatConfig::Conduction::ClearyMonaghan1999Corrected : HeatConfig::Conduction::ClearyMonaghan1999;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-jitter * dx, jitter * dx);
    cases::FluidLattice<2> fl;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) {
        const Vec<2> x{{0.15 + i * dx + u(rng), 0.15 + j * dx + u(rng)}};
        fl.x.push_back(x);
        fl.phase.push_back(0);
        const double xc = x[0] - 0.5, yc = x[1] - 0.5;
        fl.temperature.push_back(field == 0 ? 1 + 2 * x[0] - 3 * x[1] : xc * xc + yc * yc);
      }
    CaseSolver<2, WendlandC2<2>> s(c, fl, {});
    s.evaluate();
    const auto& f = s.fluid();
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.id[i] == mid * m + mid) return f.dHdt[i] / cap;  // dT/dt [K/s]
    return std::nan("");
  };
  const double scale = a * std::hypot(2.0, 3.0) / dx;  // a |∇T| / dx [K/s]
  EXPECT_NEAR(centre_rate(false, 0, 0), 0.0, 1e-10 * scale);
  EXPECT_NEAR(centre_rate(true, 0, 0), 0.0, 1e-10 * scale);
  EXPECT_GT(std::abs(centre_rate(false, 0.2, 0)), 1e-2 * scale);
  EXPECT_NEAR(centre_rate(true, 0.2, 0), 0.0, 1e-10 * scale);
  EXPECT_NEAR(centre_rate(false, 0, 1) / (4 * a), 1.0025, 5e-3);
  EXPECT_NEAR(centre_rate(true, 0, 1), centre_rate(false, 0, 1), 1e-10 * 4 * a);
}

TEST(ConductionClearyMonaghan1999Corrected, LinearTemperatureOffTheLatticeGivesNoHeat3D) {
  // The same in 3-D: a 9 × 9 × 9 lattice moved at random by up to 0.2 dx, T = 1 + 2x − 3y + z.
  const double dx = 0.05, k = 2, cap = 3, rho0 = 1000, a = k / (rho0 * cap);
  const int m = 9, mid = 4;
  auto centre_rate = [&](bool corrected) {
    SimulationConfig c;
    c.dim = 3;
    c.domain_min = {0, 0, 0};
    c.domain_max = {1, 1, 1};
    for (auto& b : c.boundary) b = {BoundaryKind::Open, BoundaryKind::Open};
    c.dx = dx;
    c.phases = {{"a", rho0, 1e-3, 7, k, cap, 0}};
    c.sound_speed = 20;
    c.gravity = {0, 0, 0};
    c.heat.enabled = true;
    c.heat.conduction = corrected ? HeatConfig::Conduction::ClearyMonaghan1999Corrected : HeatConfig::Conduction::ClearyMonaghan1999;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.2 * dx, 0.2 * dx);
    cases::FluidLattice<3> fl;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j)
        for (int l = 0; l < m; ++l) {
          const Vec<3> x{{0.3 + i * dx + u(rng), 0.3 + j * dx + u(rng), 0.3 + l * dx + u(rng)}};
          fl.x.push_back(x);
          fl.phase.push_back(0);
          fl.temperature.push_back(1 + 2 * x[0] - 3 * x[1] + x[2]);
        }
    CaseSolver<3, WendlandC2<3>> s(c, fl, {});
    s.evaluate();
    const auto& f = s.fluid();
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.id[i] == (mid * m + mid) * m + mid) return f.dHdt[i] / cap;
    return std::nan("");
  };
  const double scale = a * std::sqrt(14.0) / dx;
  EXPECT_GT(std::abs(centre_rate(false)), 1e-2 * scale);
  EXPECT_NEAR(centre_rate(true), 0.0, 1e-10 * scale);
}

TEST(HeatTransfer, TotalHeatIsConservedInAnAdiabaticBox) {
  // A closed box, all sides adiabatic, two materials, a random temperature field; once with the
  // particles still, once with a Boussinesq flow, and once with one material, a flow and
  // particle shifting (which moves each particle with its own heat). The walls take the
  // exchange-weighted mean temperature of their fluid neighbours, so no heat crosses them:
  // Σ m H stays put to round-off.
  for (int run = 0; run < 3; ++run) {
    const bool flow = run > 0, shifting = run == 2;
    SimulationConfig c = two_material_config(0.05);
    if (shifting) {
      c.phases.resize(1);
      c.shifting = ShiftingKind::Fickian;
      c.shifting_coefficient = 2;
    }
    c.domain_max = {1, 1};
    for (int d = 0; d < 2; ++d) c.boundary[d] = {BoundaryKind::NoSlip, BoundaryKind::NoSlip};
    c.heat.conduction_only = !flow;
    if (flow) {
      c.phases[0].viscosity = 1;
      c.phases[0].expansion = 0.01;
      if (!shifting) {
        c.phases[1].viscosity = 2;
        c.phases[1].expansion = 0.02;
      }
      c.heat.buoyancy = HeatConfig::Buoyancy::Boussinesq;
      c.heat.weight = false;
      c.gravity = {0, -10};
    }
    cases::FluidLattice<2> fl;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j) {
        fl.x.push_back(Vec<2>{{(i + 0.5) * 0.05, (j + 0.5) * 0.05}});
        fl.phase.push_back(i < 10 || shifting ? 0 : 1);
        fl.temperature.push_back(u(rng));
      }
    CaseSolver<2, WendlandC2<2>> s(c, fl, cases::fill_walls<2>(c));
    const double q0 = total_heat(s.fluid());
    double spread0 = 0;
    for (double t : s.fluid().T) spread0 = std::max(spread0, std::abs(t - 0.5));
    for (int k = 0; k < 50; ++k) s.step();
    const double q1 = total_heat(s.fluid());
    const char* what = shifting ? "with flow and shifting" : (flow ? "with flow" : "still");
    EXPECT_NEAR(q1, q0, 1e-12 * std::abs(q0)) << what;
    if (shifting) {  // the shift did act
      double shift_max = 0;
      for (const auto& g : s.fluid().shift) shift_max = std::max(shift_max, norm(g));
      EXPECT_GT(shift_max, 0.0);
    }
    double spread1 = 0;
    for (double t : s.fluid().T) spread1 = std::max(spread1, std::abs(t - 0.5));
    EXPECT_LT(spread1, spread0);  // and heat did flow (the field smoothed out)
  }
}

// The projection schemes integrate the enthalpy too: the box of the test above (one material,
// a Boussinesq flow, a random temperature field) keeps its total heat to round-off while the
// field smooths out, and after t = 0.02 at the same step its temperatures match the weakly
// compressible scheme's (the same conduction operator; the two differ by their time integration,
// explicit Euler against kick-drift-kick, and slightly different flows): the rms difference is
// below 0.1 % of the rms change of either (1e-4 measured). Before the projection schemes
// integrated the enthalpy, their temperatures stayed at the initial field: a ratio of 1.
TEST(HeatTransfer, ProjectionSchemesIntegrateTheEnthalpy) {
  auto config = [](SchemeKind scheme) {
    SimulationConfig c = two_material_config(0.05);
    c.phases.resize(1);
    c.phases[0].viscosity = 1;
    c.phases[0].expansion = 0.01;
    c.phases[0].conductivity = 200;  // a = k/(rho c) = 0.067: over t = 0.02 heat spreads about one spacing
    for (int d = 0; d < 2; ++d) c.boundary[d] = {BoundaryKind::NoSlip, BoundaryKind::NoSlip};
    c.heat.conduction_only = false;
    c.heat.buoyancy = HeatConfig::Buoyancy::Boussinesq;
    c.heat.weight = false;
    c.gravity = {0, -10};
    c.scheme = scheme;
    c.t_end = 1;
    c.dt_max = 5e-4;  // both schemes at the same step (the projection's own would be the thermal limit, 0.01)
    return c;
  };
  cases::FluidLattice<2> fl;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      fl.x.push_back(Vec<2>{{(i + 0.5) * 0.05, (j + 0.5) * 0.05}});
      fl.phase.push_back(0);
      fl.temperature.push_back(u(rng));
    }
  const double t_end = 0.02;
  auto run = [&](SchemeKind scheme) {
    SimulationConfig c = config(scheme);
    CaseSolver<2, WendlandC2<2>> s(c, fl, cases::fill_walls<2>(c));
    const double q0 = total_heat(s.fluid());
    while (s.time() < t_end - 1e-12) {
      s.clip_dt_to(t_end);
      s.step();
    }
    EXPECT_NEAR(total_heat(s.fluid()), q0, 1e-12 * std::abs(q0)) << static_cast<int>(scheme);
    std::vector<double> t(fl.x.size());
    for (std::size_t i = 0; i < s.fluid().size(); ++i) t[static_cast<std::size_t>(s.fluid().id[i])] = s.fluid().T[i];
    return t;
  };
  const auto wc = run(SchemeKind::WcsphHuAdams2006);
  for (SchemeKind k : {SchemeKind::ProjectionGps, SchemeKind::ProjectionPps}) {
    const auto pj = run(k);
    double change = 0, change_pj = 0, diff = 0;
    for (std::size_t i = 0; i < wc.size(); ++i) {
      change += (wc[i] - fl.temperature[i]) * (wc[i] - fl.temperature[i]);
      change_pj += (pj[i] - fl.temperature[i]) * (pj[i] - fl.temperature[i]);
      diff += (pj[i] - wc[i]) * (pj[i] - wc[i]);
    }
    EXPECT_GT(change, 1e-3 * wc.size());  // heat did flow
    std::printf("scheme %d: rms change %.4g (wcsph) %.4g (projection), rms difference %.4g\n", static_cast<int>(k),
                std::sqrt(change / wc.size()), std::sqrt(change_pj / wc.size()), std::sqrt(diff / wc.size()));
    EXPECT_LT(std::sqrt(diff / change), 1e-3) << "scheme " << static_cast<int>(k);
    EXPECT_LT(std::sqrt(diff / change_pj), 1e-3) << "scheme " << static_cast<int>(k);
  }
}

TEST(HeatTransfer, FixedFluxWallPutsInItsFlux) {
  // A box with a fixed flux q on y_min and adiabatic elsewhere: the heat rate into the fluid is
  // q times the side's length (the ghost-gradient pairs sum to q per unit area, within the
  // lattice's quadrature error).
  SimulationConfig c = two_material_config(0.02);
  c.phases.resize(1);
  for (int d = 0; d < 2; ++d) c.boundary[d] = {BoundaryKind::NoSlip, BoundaryKind::NoSlip};
  c.heat.walls[1][0] = {ThermalWallConfig::Kind::HeatFlux, "", 40.0, ""};
  c.regions = {RegionConfig{}};
  c.regions[0].min = {0, 0};
  c.regions[0].max = {1, 1};
  c.heat.initial_temperature = "1 + x*y";
  CaseSolver<2, WendlandC2<2>> s(c, cases::fill_fluid<2>(c), cases::fill_walls<2>(c));
  double rate = 0;
  for (std::size_t i = 0; i < s.fluid().size(); ++i) rate += s.fluid().mass[i] * s.fluid().dHdt[i];
  EXPECT_NEAR(rate, 40.0 * 1.0, 0.02 * 40.0);
}

namespace {

// One fluid particle at (0.5, 0.5) of temperature T, alone in a one-phase case with the given
// buoyancy, without the weight, β = 0.5, T_ref = 1 and g = (0, −2).
struct OneParticle {
  SimulationConfig c;
  cases::FluidLattice<2> fl;
};
OneParticle one_particle_without_weight(HeatConfig::Buoyancy buoyancy, double temperature) {
  OneParticle o{two_material_config(0.1), {}};
  SimulationConfig& c = o.c;
  c.phases.resize(1);
  c.phases[0].expansion = 0.5;
  c.heat.conduction_only = false;
  c.heat.buoyancy = buoyancy;
  c.heat.weight = false;
  c.heat.reference_temperature = 1;
  c.gravity = {0, -2};
  o.fl.x = {Vec<2>{{0.5, 0.5}}};
  o.fl.phase = {0};
  o.fl.temperature = {temperature};
  return o;
}

}  // namespace

TEST(HeatTransfer, BoussinesqBodyForce) {
  EXPECT_DOUBLE_EQ(BoussinesqBuoyancy::factor(1, 0.01, 30, 20), 0.9);
  EXPECT_DOUBLE_EQ(BoussinesqBuoyancy::factor(0, 0.01, 30, 20), -0.1);
  EXPECT_EQ(BoussinesqBuoyancy::factor(1, 0, 30, 20), 1.0);  // exactly g without expansion
  // A still, uniform fluid at rest without weight: only the buoyancy -beta (T - T_ref) g acts.
  const auto [c, fl] = one_particle_without_weight(HeatConfig::Buoyancy::Boussinesq, 3.0);
  CaseSolver<2, WendlandC2<2>> s(c, fl, {});
  EXPECT_NEAR(s.fluid().a[0][1], -0.5 * (3.0 - 1.0) * -2.0, 1e-12);  // +2: the warm particle rises
  EXPECT_EQ(s.fluid().a[0][0], 0.0);
}

TEST(HeatTransfer, BoussinesqReferenceTemperatureVariesAlongGravity) {
  // T_ref(x) = T_0 + G·x with G along g: the lone particle at (0.5, 0.5) with T = 3 feels
  // −β (T − T_0 − G·x) g = −0.5 (3 − (1 + 0.8 × 0.5)) (−2) = +1.6.
  auto [c, fl] = one_particle_without_weight(HeatConfig::Buoyancy::Boussinesq, 3.0);
  c.heat.reference_temperature_gradient = {0.0, 0.8};
  CaseSolver<2, WendlandC2<2>> s(c, fl, {});
  EXPECT_NEAR(s.fluid().a[0][1], -0.5 * (3.0 - (1.0 + 0.8 * 0.5)) * -2.0, 1e-12);
  EXPECT_EQ(s.fluid().a[0][0], 0.0);
}

TEST(HeatTransfer, ReferenceDensityWithoutWeightHasTheSplitBodyForce) {
  // Non-Boussinesq without the weight: the hydrostatic pressure of rho0 is split off, and a
  // particle feels g (1 - rho0/rho) with its own density rho = m sigma (no neighbours here, so
  // no pressure force).
  EXPECT_DOUBLE_EQ(ThermalReferenceDensitySzewc2011::body_factor(0, 950), 1.0);  // the full weight
  EXPECT_DOUBLE_EQ(ThermalReferenceDensitySzewc2011::body_factor(1000, 800), -0.25);
  auto [c, fl] = one_particle_without_weight(HeatConfig::Buoyancy::ReferenceDensity, 1.2);
  c.max_density_deviation = 2;  // one particle alone is far below the lattice density
  CaseSolver<2, WendlandC2<2>> s(c, fl, {});
  const double rho = s.fluid().rho[0], rho0 = c.phases[0].density;
  ASSERT_LT(rho, rho0);  // alone, its number density is the kernel's centre value only
  EXPECT_NEAR(s.fluid().a[0][1], -2.0 * (1 - rho0 / rho), 1e-12 * std::abs(2.0 * rho0 / rho));
  EXPECT_GT(s.fluid().a[0][1], 0.0);  // lighter than rho0: it rises
  EXPECT_EQ(s.fluid().a[0][0], 0.0);
}

TEST(HeatTransfer, ReferenceDensityFollowsTemperature) {
  const TaitEos e{1000, 7, 1000 * 400.0 / 7, 0};
  // A particle at the density rho0 (1 - beta (T - T_ref)) has the background pressure.
  const double beta = 1e-3, T = 50, Tref = 20;
  EXPECT_NEAR(ThermalReferenceDensitySzewc2011::pressure(e, 1000 * (1 - beta * (T - Tref)), beta, T, Tref), 0, 1e-9);
  EXPECT_DOUBLE_EQ(ThermalReferenceDensitySzewc2011::pressure(e, 1000, beta, T, Tref), e.pressure(1000 / 0.97));
  EXPECT_GT(ThermalReferenceDensitySzewc2011::pressure(e, 1000, beta, T, Tref), 0);  // warm fluid at rho0 is compressed
}

namespace {

// A box [0, max] of one phase (k = 1) at rest with the given temperature field, no-slip walls on
// every side (the wall heat-flux tests set the thermal sides and any periodic axis).
SimulationConfig given_field_box(double dx, std::array<double, 2> max, const char* temperature) {
  SimulationConfig c = two_material_config(dx);
  c.phases.resize(1);
  c.phases[0].conductivity = 1;
  c.domain_max = {max[0], max[1]};
  for (int d = 0; d < 2; ++d) c.boundary[d] = {BoundaryKind::NoSlip, BoundaryKind::NoSlip};
  c.regions = {RegionConfig{}};
  c.regions[0].min = {0, 0};
  c.regions[0].max = {max[0], max[1]};
  c.heat.initial_temperature = temperature;
  return c;
}

// The wall-flux diagnostics' parameters for a solver: k = 1, η² = (0.01 h)², s0².
struct FluxParameters {
  std::vector<Real> k;
  Real eta2, s02;
};
template <class Solver>
FluxParameters flux_parameters(const Solver& s, double dx) {
  const double h = s.kernel().h;
  return {{1.0}, 1e-4 * h * h, ConductionClearyMonaghan1999::volume_scale2<2>(s.kernel(), dx)};
}

}  // namespace

TEST(WallHeatFlux, LocalNusseltOfAGivenFieldByTheMethodOfPlanes) {
  // The fluid of a unit box at rest with T = (1 − x) g(y), g = 1 + ½ cos 2πy (zero slope at the
  // adiabatic top and bottom, so that their even continuation is consistent with it), hot wall
  // x = 0 at T = g(y), cold wall x = 1 at T = 0. The heat flux into the cold wall is
  // −k ∂T/∂x = k g(y), so with L = k = ΔT = 1 the local Nusselt number there is g(y): its bin
  // means over bins of one spacing are (1/dx) ∫ g dy, hand-computed below. The method of planes
  // must give every bin, the two end bins included, within 1 %, and the bins must sum to the
  // side's total; binning each wall particle's heat at its own position loses the corner
  // particles' heat from the end bins (measured: −26 % in each end bin at this spacing).
  const double dx = 0.02;
  SimulationConfig c = given_field_box(dx, {1, 1}, "(1 - x)*(1 + 0.5*cos(2*pi*y))");
  c.heat.walls[0][0] = {ThermalWallConfig::Kind::Temperature, "1 + 0.5*cos(2*pi*y)", 0, ""};
  c.heat.walls[0][1] = {ThermalWallConfig::Kind::Temperature, "0", 0, ""};
  CaseSolver<2, WendlandC2<2>> s(c, cases::fill_fluid<2>(c), cases::fill_walls<2>(c));
  const auto fp = flux_parameters(s, dx);
  const auto inflow = wall_heat_inflow<2>(s.fluid(), s.walls(), s.fluid_cells(), s.kernel(), fp.k, fp.eta2, fp.s02);
  const auto by_particle = wall_nusselt<2>(s.walls(), inflow, 1, 1, 0, 1, dx, 1, 1, 1);
  const auto planes = wall_nusselt_through_surface<2>(s.fluid(), s.walls(), s.fluid_cells(), s.kernel(), fp.k, fp.eta2, fp.s02, 1,
                                                      1.0, 1, 0, 1, dx, 1, 1, 1);
  ASSERT_EQ(planes.nu.size(), 50u);
  const double pi = std::acos(-1.0);
  double worst = 0, worst_particle_inner = 0, sum = 0;
  for (std::size_t b = 0; b < planes.nu.size(); ++b) {
    const double y0 = b * dx, y1 = y0 + dx;
    const double exact = 1 + 0.5 * (std::sin(2 * pi * y1) - std::sin(2 * pi * y0)) / (2 * pi * dx);
    worst = std::max(worst, std::abs(planes.nu[b] / exact - 1));
    if (b > 0 && b + 1 < planes.nu.size()) worst_particle_inner = std::max(worst_particle_inner, std::abs(by_particle.nu[b] / exact - 1));
    sum += planes.nu[b] * dx;
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_NEAR(sum, planes.mean, 1e-12);
  EXPECT_NEAR(planes.mean, by_particle.mean, 1e-12);
  EXPECT_NEAR(planes.mean, 1.0, 0.02);
  // The wall-particle binning's end bins lack the corner particles' heat.
  const double exact0 = 1 + 0.5 * std::sin(2 * pi * dx) / (2 * pi * dx);
  EXPECT_LT(by_particle.nu.front(), 0.9 * exact0);
  RecordProperty("worst_bin_error_planes", std::to_string(worst));
  std::printf("method of planes: worst bin %.4f; end bins %.4f %.4f against %.4f; wall-particle bins %.4f %.4f, worst inner bin %.4f\n",
              worst, planes.nu.front(), planes.nu.back(), exact0, by_particle.nu.front(), by_particle.nu.back(), worst_particle_inner);
}

TEST(WallHeatFlux, BoundaryLayerProfileIsExchangedToFirstOrder) {
  // A thermal boundary layer on the cold wall x = 1: T = 1 − exp(−s/δ), s = 1 − x, whose exact
  // flux into the wall gives Nu = 1/δ (L = k = ΔT = 1). The fixed-temperature side's
  // linear-exact continuation extrapolates the profile with its secant slope between the wall
  // and the Shepard centroid, so a curved profile exchanges less than its wall gradient, by an
  // error of first order in dx/δ (measured: −6.8 % at δ = 7.5 dx, −3.6 % at 15 dx; about the
  // thickness of the heated cavity's thermal layer at the top of its cold wall at 60 × 60 and at
  // 120 × 120). The test holds it to that: within 8 % and 4 %, and halving with dx/δ.
  std::array<double, 2> err{};
  const double delta = 0.125;
  for (int i = 0; i < 2; ++i) {
    const int n = 60 * (i + 1);
    const double dx = 1.0 / n;
    SimulationConfig c = given_field_box(dx, {1, 1}, "1 - exp(-(1 - x)/0.125)");
    c.heat.walls[0][0] = {ThermalWallConfig::Kind::Temperature, "1", 0, ""};
    c.heat.walls[0][1] = {ThermalWallConfig::Kind::Temperature, "0", 0, ""};
    CaseSolver<2, WendlandC2<2>> s(c, cases::fill_fluid<2>(c), cases::fill_walls<2>(c));
    const auto fp = flux_parameters(s, dx);
    const auto nu = wall_nusselt_through_surface<2>(s.fluid(), s.walls(), s.fluid_cells(), s.kernel(), fp.k, fp.eta2, fp.s02, 1,
                                                    1.0, 1, 0, 1, dx, 1, 1, 1);
    err[static_cast<std::size_t>(i)] = nu.nu[static_cast<std::size_t>(n / 2)] * delta - 1;
  }
  std::printf("boundary layer delta = 0.125: exchanged heat %+.4f at 7.5 dx, %+.4f at 15 dx\n", err[0], err[1]);
  EXPECT_LT(err[0], 0);
  EXPECT_GT(err[0], -0.08);
  EXPECT_LT(err[1], 0);
  EXPECT_GT(err[1], -0.04);
  EXPECT_NEAR(err[0] / err[1], 2.0, 0.3);
}

TEST(WallHeatFlux, MethodOfPlanesWrapsAlongAPeriodicSide) {
  // A layer periodic in x between a hot plate y = 0 and a cold plate y = 1 (T = 0), with
  // T = (1 − y) g(x), g = 1 + ½ sin πx (period 2): the heat into the cold plate is k g(x) per
  // unit length, so its local Nu is g, and its bin means (1/dx) ∫ g dx are hand-computed below.
  // The crossings beyond either end of the period wrap round into the bins at the other end.
  // (Clamped into the end bins instead they give nearly the same here, 1.0167 against 1.0168 in
  // the first bin: a crossing lies within h/2 of the end, where g is continuous across it.)
  const double dx = 0.025;
  SimulationConfig c = given_field_box(dx, {2, 1}, "(1 - y)*(1 + 0.5*sin(pi*x))");
  c.boundary[0] = {BoundaryKind::Periodic, BoundaryKind::Periodic};
  c.heat.walls[1][0] = {ThermalWallConfig::Kind::Temperature, "1 + 0.5*sin(pi*x)", 0, ""};
  c.heat.walls[1][1] = {ThermalWallConfig::Kind::Temperature, "0", 0, ""};
  CaseSolver<2, WendlandC2<2>> s(c, cases::fill_fluid<2>(c), cases::fill_walls<2>(c));
  const auto fp = flux_parameters(s, dx);
  const auto q = wall_heat_through_surface<2>(s.fluid(), s.walls(), s.fluid_cells(), s.kernel(), fp.k, fp.eta2, fp.s02, 3, 1.0, 0,
                                              0, 2, dx, /*periodic=*/true);
  const auto inflow = wall_heat_inflow<2>(s.fluid(), s.walls(), s.fluid_cells(), s.kernel(), fp.k, fp.eta2, fp.s02);
  const auto total = wall_nusselt<2>(s.walls(), inflow, 3, 0, 0, 2, dx, 1, 1, 1);
  ASSERT_EQ(q.size(), 80u);
  const double pi = std::acos(-1.0);
  double sum = 0, worst = 0;
  for (std::size_t b = 0; b < q.size(); ++b) {
    const double x0 = b * dx, x1 = x0 + dx;
    const double exact = 1 + 0.5 * (std::cos(pi * x0) - std::cos(pi * x1)) / (pi * dx);
    worst = std::max(worst, std::abs(q[b] / dx / exact - 1));
    sum += q[b];
  }
  std::printf("periodic plate: worst bin %.4f, first %.4f, last %.4f\n", worst, q.front() / dx, q.back() / dx);
  EXPECT_LT(worst, 0.005);
  EXPECT_NEAR(sum, total.total, 1e-12 * std::abs(total.total));
}
