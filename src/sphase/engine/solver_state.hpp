#pragma once
// What decides how a run continues, as written to and read from checkpoints (io/checkpoint):
// the particles in their current order, the positions at the last neighbour-list build (which
// decide the lists and the next rebuild), and the scalars.
#include <array>
#include <vector>

#include "sphase/core/particle_set.hpp"

namespace sphase {

/// Which limit set the current time step (reported in logs and progress).
enum class StepLimit { Acoustic, Viscous, BodyForce, Maximum, Thermal, Capillary, Advective };

inline const char* step_limit_name(StepLimit l) {
  switch (l) {
    case StepLimit::Viscous: return "viscous";
    case StepLimit::BodyForce: return "body_force";
    case StepLimit::Maximum: return "maximum";
    case StepLimit::Thermal: return "thermal";
    case StepLimit::Capillary: return "capillary";
    case StepLimit::Advective: return "advective";
    case StepLimit::Acoustic: break;
  }
  return "acoustic";
}

inline constexpr StepLimit kAllStepLimits[] = {StepLimit::Acoustic, StepLimit::Viscous, StepLimit::BodyForce,
                                               StepLimit::Maximum, StepLimit::Thermal, StepLimit::Capillary, StepLimit::Advective};

/// What boiling (engine/schemes/boiling.hpp) has done since t = 0, for the mass and energy
/// balances of diagnostics.csv; checkpointed. Counts are whole numbers held as doubles.
struct BoilingTally {
  enum Index : int {
    created,        // vapour particles created [-]
    absorbed,       // vapour particles absorbed by condensation [-]
    merged,         // liquid particles merged into their neighbours (mass-conserving model) [-]
    mass_created,   // the vapour mass created [kg]
    mass_absorbed,  // the vapour mass absorbed [kg]
    latent,         // heat the interface took from the liquid, L ∫ ṁ dt (condensation counts negative) [J]
    reservoir,      // pushing: the energy the liquid reservoir supplied with the vapour it created, less what it took back [J]
    rate,           // the interfacial mass-transfer rate of the last step, (its interface heat)/(L Δt) [kg/s]
    size
  };
  static constexpr const char* names[] = {"boiling_created", "boiling_absorbed", "boiling_merged", "boiling_mass_created",
                                          "boiling_mass_absorbed", "boiling_latent", "boiling_reservoir", "boiling_rate"};
  std::array<double, size> v{};
  double& operator[](Index k) { return v[k]; }
  double operator[](Index k) const { return v[k]; }
};

template <int D>
struct SolverState {
  FluidSet<D> fluid;   // enabled columns only; fluid.next_id() is the id of the next new particle
  WallSet<D> walls;
  std::vector<Vec<D>> x_at_build;
  Real time = 0, dt = 0, dt_initial = 0;
  long steps = 0, list_builds = 0;
  StepLimit limit = StepLimit::Acoustic;
  Real heat_in = 0;  // the heat the energy equation took in since t = 0 [J] (ParticleSystem::heat_in)
  BoilingTally boiling{};
};

}  // namespace sphase
