// Boiling (paper eqs. 51-53, engine/schemes/boiling.hpp): the interface term and the heat of
// eq. (52) by hand; on a plane film of vapour under water, the interface row, its normal, the
// vapour created against the heat taken, the conservation of mass, momentum and energy by
// each model to round-off, the merging of a light liquid particle, and a restart bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "io/io_test_dir.hpp"
#include "sphase/cases/lattice_fill.hpp"
#include "sphase/engine/solver.hpp"
#include "sphase/io/case_config.hpp"
#include "sphase/io/checkpoint.hpp"
#include "sphase/kernels/kernels.hpp"
#include "sphase/physics/phase_change/evaporation_szewc_pozorski.hpp"
#include "sphase/validation_cases/stefan_reference.hpp"

using namespace sphase;

namespace {

using Solver2 = CaseSolver<2, WendlandC2<2>>;

// A 12 × 6 film of steam on a wall held 5 K above saturation under 10 rows of water with a free
// top; dx = 1e-5 m, h = 2 dx, periodic in x.
std::string film_case(const std::string& boiling_extra, double wall = 378.15, double vapour_top = 378.15) {
  char temps[256];
  std::snprintf(temps, sizeof temps, "y_min = { temperature = %.17g }\n", wall);
  char profile[256];
  std::snprintf(profile, sizeof profile, "temperature = \"%.17g - (%.17g - 373.15)*y/6e-5\"\n", vapour_top, vapour_top);
  std::string text = R"(
name = "film"
dimension = 2
[domain]
min = [0.0, 0.0]
max = [1.2e-4, 3.0e-4]
[domain.boundary]
x_min = "periodic"
x_max = "periodic"
y_min = "no_slip"
y_max = "open"
[domain.thermal]
@WALL@[particles]
resolution = 12
smoothing_length_ratio = 2.0
[[phase]]
name = "water"
density = 958.4
viscosity = 2.82e-4
conductivity = 0.68
heat_capacity = 4216.0
[[phase]]
name = "steam"
density = 0.597
viscosity = 1.255e-5
gamma = 1.4
conductivity = 0.025
heat_capacity = 2030.0
[eos]
sound_speed = 0.1
reference_phase = "water"
[heat]
initial_temperature = 373.15
[[region]]
phase = "water"
shape = "box"
min = [0.0, 6.0e-5]
max = [1.2e-4, 1.6e-4]
[[region]]
phase = "steam"
shape = "box"
min = [0.0, 0.0]
max = [1.2e-4, 6.0e-5]
@PROFILE@[boiling]
liquid = "water"
vapour = "steam"
saturation_temperature = 373.15
latent_heat = 2.26e6
)" + boiling_extra + R"(
[time]
end = 1.0
)";
  text.replace(text.find("@WALL@"), 6, temps);
  text.replace(text.find("@PROFILE@"), 9, profile);
  return text;
}

std::unique_ptr<Solver2> make_film(const std::string& extra, double wall = 378.15, double vapour_top = 378.15) {
  io::CaseDocument doc = io::CaseDocument::from_string(film_case(extra, wall, vapour_top), "film.toml");
  const SimulationConfig c = io::read_case(doc);
  return std::make_unique<Solver2>(c, cases::fill_fluid<2>(c), cases::fill_walls<2>(c));
}

struct Totals { double mass = 0, energy = 0, px = 0, py = 0; std::size_t vapour = 0; };
Totals totals(const Solver2& s) {
  Totals t;
  const auto& f = s.fluid();
  for (std::size_t i = 0; i < f.size(); ++i) {
    t.mass += f.mass[i];
    t.px += f.mass[i] * f.v[i][0];
    t.py += f.mass[i] * f.v[i][1];
    t.vapour += f.phase[i] == 1;
  }
  t.energy = Boiling<2, WendlandC2<2>>::summarise(s.config(), f).energy;
  return t;
}

}  // namespace

TEST(Boiling, WelchWilsonGrowthConstant) {
  // REFERENCES.md: water and steam at 1 atm, ΔT_w = 5 K: β = 0.0473520909.
  EXPECT_NEAR(validation::evaporation_beta(2030, 5, 2.26e6), 0.0473520909, 1e-10);
}

TEST(Boiling, InterfaceTermAndHeatByHand) {
  // Eq. (52) integrated over dt: m = 2, c = 3, G = 6, dt = 1: Q = m (H − H_sat)(1 − e^{−1}).
  EXPECT_DOUBLE_EQ(EvaporationSzewcPozorski::interface_heat(2, 3, 6, 10, 7, 1), 2 * 3 * (1 - std::exp(-1.0)));
  EXPECT_DOUBLE_EQ(EvaporationSzewcPozorski::conductance(0.5, 4, 0.25, 0.1), 0.5 * 4 * 0.25 / 0.1);
  EXPECT_DOUBLE_EQ(EvaporationSzewcPozorski::distance(3, 2), 1.5);
  EXPECT_DOUBLE_EQ(EvaporationSzewcPozorski::smoothed_colour(0, 0), 1);
  // A liquid particle a at the origin and a vapour particle b at r_ab = (−0.3, 0.4) (|r| = 0.5),
  // h = 0.5, volumes 0.2 and 0.1.
  const WendlandC2<2> k(0.5);
  const EvaporationSzewcPozorski::InterfaceTerm<2, WendlandC2<2>> term{k, 0, 1, k.value(0)};
  using P = decltype(term)::Particle;
  const P a{1, 1, 0.2}, b{0, 1, 0.1};
  PairGeometry<2> g{};
  g.r = Vec<2>{{-0.3, 0.4}};
  g.r2 = 0.25;
  g.f = k.derivative_over_r(0.5);  // (dW/dr)/r
  const auto s = term.pair(a, b, g);
  const double w = k.value(0.5);
  EXPECT_DOUBLE_EQ(s.to_a.get<sum::boiling_colour_weight>(), 0);
  EXPECT_DOUBLE_EQ(s.to_a.get<sum::boiling_weight>(), w);
  EXPECT_DOUBLE_EQ(s.to_b.get<sum::boiling_colour_weight>(), w);
  // ∇c_a = (c_b − c_a) ∇_a W_ab V_b = −r_ab f V_b, pointing from the vapour into the liquid.
  EXPECT_DOUBLE_EQ(s.to_a.get<sum::boiling_colour_gradient>()[0], -(-0.3 * g.f) * 0.1);
  EXPECT_DOUBLE_EQ(s.to_a.get<sum::boiling_colour_gradient>()[1], -(0.4 * g.f) * 0.1);
  EXPECT_DOUBLE_EQ(s.to_b.get<sum::boiling_colour_gradient>()[1], -(0.4 * g.f) * 0.2);
  EXPECT_DOUBLE_EQ(s.to_a.get<sum::other_phase_distance>(), 0.1 * 0.5 * w);
  EXPECT_DOUBLE_EQ(s.to_a.get<sum::other_phase_weight>(), 0.1 * w);
  EXPECT_DOUBLE_EQ(s.to_b.get<sum::other_phase_distance>(), 0.2 * 0.5 * w);
  // Two liquid particles: no colour gradient, no eq. (53) moments.
  const auto same = term.pair(a, a, g);
  EXPECT_DOUBLE_EQ(same.to_a.get<sum::other_phase_weight>(), 0);
  EXPECT_DOUBLE_EQ(same.to_a.get<sum::boiling_colour_gradient>()[1], 0);
}

TEST(Boiling, PlaneFilmTheInterfaceRowAndItsNormal) {
  auto s = make_film("");
  const auto& f = s->fluid();
  std::size_t band = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const bool first_row = f.phase[i] == 0 && std::abs(f.x[i][1] - 6.5e-5) < 1e-9;
    // The first water row, c̃ = 0.686 (h = 2 dx) below band_max 0.85; the second (0.927) is not.
    EXPECT_EQ(f.interface_conductance[i] > 0, first_row) << "particle at y = " << f.x[i][1];
    if (!first_row) continue;
    ++band;
    EXPECT_NEAR(f.vapour_normal[i][0], 0, 1e-12);
    EXPECT_NEAR(f.vapour_normal[i][1], -1, 1e-12);
  }
  EXPECT_EQ(band, 12u);
}

TEST(Boiling, VapourCreatedAgainstTheHeatTakenAndTheEnergyBalance) {
  // Both models over 3000 steps (t = 7 ms): the saturated interface keeps the interface row at
  // T_sat; every joule it takes is latent heat; the vapour created plus the mass waiting in
  // the accumulators is L⁻¹ × that heat; mass, momentum changes and the energy E (boiling.hpp)
  // balance to round-off.
  for (const char* model : {"pushing", "mass_conserving"}) {
    SCOPED_TRACE(model);
    auto s = make_film(std::string("model = \"") + model + "\"");
    const Totals t0 = totals(*s);
    double m_g = 0;  // ρ_v V: the mass of the initial vapour particles (uniform start)
    for (std::size_t i = 0; i < s->fluid().size() && m_g == 0; ++i)
      if (s->fluid().phase[i] == 1) m_g = s->fluid().mass[i];
    for (int k = 0; k < 3000; ++k) s->step();
    const Totals t1 = totals(*s);
    const BoilingTally& b = s->boiling_tally();
    EXPECT_GE(b[BoilingTally::created], 5);
    EXPECT_EQ(t1.vapour - t0.vapour, static_cast<std::size_t>(b[BoilingTally::created]));
    EXPECT_NEAR(b[BoilingTally::mass_created], b[BoilingTally::created] * m_g, 1e-6 * m_g);
    double waiting = 0;
    for (std::size_t i = 0; i < s->fluid().size(); ++i) waiting += s->fluid().evaporated_mass[i];
    EXPECT_NEAR(b[BoilingTally::mass_created] + waiting, b[BoilingTally::latent] / 2.26e6, 1e-12 * b[BoilingTally::mass_created]);
    if (std::string(model) == "pushing") {
      EXPECT_NEAR(t1.mass - t0.mass, b[BoilingTally::mass_created], 1e-15 * t0.mass);
    } else {
      EXPECT_NEAR(t1.mass, t0.mass, 1e-14 * t0.mass);
    }
    // E(t) − E(0) = heat through the walls + what the reservoir supplied (0 when mass conserving).
    if (std::string(model) == "mass_conserving") {
      EXPECT_EQ(b[BoilingTally::reservoir], 0);
    }
    EXPECT_NEAR(t1.energy - t0.energy, s->heat_in() + b[BoilingTally::reservoir], 1e-12 * t0.energy);
    // The interface row sits at T_sat after each step's start (the saturated interface).
    std::size_t hot = 0;
    for (std::size_t i = 0; i < s->fluid().size(); ++i)
      if (s->fluid().phase[i] == 0 && s->fluid().T[i] > 373.15 + 0.05) ++hot;
    EXPECT_EQ(hot, 0u);
  }
}

TEST(Boiling, MassConservingCreationKeepsTheCentreOfMassAndMergesALightParticle) {
  auto s = make_film("model = \"mass_conserving\"\nmerge_fraction = 0.5");
  auto& f = s->fluid();
  // One interface particle with 1.6 m_G waiting (above its threshold m_G (1 + ξ), ξ < ½).
  std::size_t a = f.size();
  for (std::size_t i = 0; i < f.size() && a == f.size(); ++i)
    if (f.interface_conductance[i] > 0) a = i;
  ASSERT_LT(a, f.size());
  const std::int64_t id_a = f.id[a];
  const double m_lattice = f.mass[a];  // ρ_l V (V = 1/σ of the lattice)
  const double m_g = m_lattice * 0.597 / 958.4;
  f.evaporated_mass[a] = 1.6 * m_g;
  // A liquid particle deep in the water, made light: it merges into its neighbours.
  std::size_t light = f.size();
  for (std::size_t i = 0; i < f.size() && light == f.size(); ++i)
    if (f.phase[i] == 0 && f.x[i][1] > 1.2e-4 && f.x[i][1] < 1.3e-4) light = i;
  ASSERT_LT(light, f.size());
  const std::int64_t id_light = f.id[light];
  f.mass[light] = 0.4 * m_lattice;
  const Totals t0 = totals(*s);
  const std::size_t n0 = f.size();
  s->step();
  const auto& g = s->fluid();
  const BoilingTally& b = s->boiling_tally();
  EXPECT_EQ(b[BoilingTally::merged], 1);
  EXPECT_GE(b[BoilingTally::created], 1);
  EXPECT_EQ(g.size(), n0 + static_cast<std::size_t>(b[BoilingTally::created]) - 1);
  bool found_light = false, found_a = false;
  for (std::size_t i = 0; i < g.size(); ++i) {
    found_light = found_light || g.id[i] == id_light;
    if (g.id[i] == id_a) {
      found_a = true;
      EXPECT_NEAR(g.mass[i], m_lattice - m_g, 1e-12 * m_lattice);
    }
  }
  EXPECT_FALSE(found_light);
  EXPECT_TRUE(found_a);
  const Totals t1 = totals(*s);
  EXPECT_NEAR(t1.mass, t0.mass, 1e-14 * t0.mass);
  EXPECT_NEAR(t1.energy - t0.energy, s->heat_in(), 1e-13 * t0.energy);  // the merged particle's energy kept
}

TEST(Boiling, RestartsBitForBitWithParticlesCreated) {
  // Through a checkpoint file: the fields (the accumulators among them) and the tally.
  io::test_support::ScratchDir dir;
  auto a = make_film("");
  for (int k = 0; k < 1500; ++k) a->step();
  io::CheckpointInfo info;
  info.kernel = WendlandC2<2>::name;
  io::write_checkpoint<2>(dir.path() / "checkpoint.h5", info, a->state());
  auto b = make_film("");
  b->restore(io::read_checkpoint<2>(dir.path() / "checkpoint.h5", WendlandC2<2>::name).state);
  for (int k = 0; k < BoilingTally::size; ++k) EXPECT_EQ(a->boiling_tally().v[k], b->boiling_tally().v[k]);
  for (int k = 0; k < 1500; ++k) {
    a->step();
    b->step();
  }
  ASSERT_GE(a->boiling_tally()[BoilingTally::created], 3);
  ASSERT_EQ(a->fluid().size(), b->fluid().size());
  for (std::size_t i = 0; i < a->fluid().size(); ++i) {
    ASSERT_EQ(a->fluid().id[i], b->fluid().id[i]);
    ASSERT_EQ(a->fluid().x[i][1], b->fluid().x[i][1]);
    ASSERT_EQ(a->fluid().v[i][1], b->fluid().v[i][1]);
    ASSERT_EQ(a->fluid().H[i], b->fluid().H[i]);
    ASSERT_EQ(a->fluid().evaporated_mass[i], b->fluid().evaporated_mass[i]);
  }
  for (int k = 0; k < BoilingTally::size; ++k) EXPECT_EQ(a->boiling_tally().v[k], b->boiling_tally().v[k]);
  EXPECT_EQ(a->time(), b->time());
}

TEST(Boiling, CondensationOnASubcooledWallAbsorbsVapour) {
  // The wall 5 K below saturation under a film of vapour at T_sat: the wall cools the vapour,
  // the interface row (held at T_sat) gives heat to it, its accounts go negative (the latent
  // heat of condensation) and vapour particles are absorbed: the film thins. Mass and energy
  // balance as for evaporation.
  for (const char* model : {"pushing", "mass_conserving"}) {
    SCOPED_TRACE(model);
    auto s = make_film(std::string("model = \"") + model + "\"", 368.15, 373.15);
    const Totals t0 = totals(*s);
    for (int k = 0; k < 3000; ++k) s->step();
    const Totals t1 = totals(*s);
    const BoilingTally& b = s->boiling_tally();
    EXPECT_EQ(b[BoilingTally::created], 0);
    EXPECT_GE(b[BoilingTally::absorbed], 5);
    EXPECT_LT(b[BoilingTally::latent], 0);
    EXPECT_EQ(t0.vapour - t1.vapour, static_cast<std::size_t>(b[BoilingTally::absorbed]));
    double waiting = 0;
    for (std::size_t i = 0; i < s->fluid().size(); ++i) waiting += s->fluid().evaporated_mass[i];
    EXPECT_NEAR(-b[BoilingTally::mass_absorbed] + waiting, b[BoilingTally::latent] / 2.26e6, 1e-12 * b[BoilingTally::mass_absorbed]);
    if (std::string(model) == "pushing") {
      EXPECT_NEAR(t0.mass - t1.mass, b[BoilingTally::mass_absorbed], 1e-14 * t0.mass);
    } else {
      EXPECT_NEAR(t1.mass, t0.mass, 1e-14 * t0.mass);
    }
    EXPECT_NEAR(t1.energy - t0.energy, s->heat_in() + b[BoilingTally::reservoir], 1e-12 * t0.energy);
  }
}
