#pragma once
// Boussinesq buoyancy (paper eqs. 37-40; METHOD.md): the density is ρ0 everywhere except in
// the body force, which becomes
//   a_body = g (1 − β (T − T_ref))                      (with the weight),
//   a_body = −β (T − T_ref) g                           (weight left out: the uniform part ρ0 g
//                                                        is balanced by a hydrostatic pressure
//                                                        that does not drive the flow, and p is
//                                                        the deviation from it),
// so warmer fluid (T > T_ref, β > 0) rises. In the non-dimensional form (eq. 38) the buoyancy is
// Ra Pr T* along the vertical: g β ΔT = Ra Pr with a = L = ΔT = 1.
// The reference temperature may vary linearly along g, T_ref(x) = T_0 + G·x with G ∥ g
// (`heat.reference_temperature_gradient`): the difference from a uniform T_0 is the body force
// β (G·x) g, with g = g ê and G = G ê the gradient of ½ β G g (ê·x)², i.e. conservative, so in a
// closed domain it changes only the hydrostatic part of the pressure, not the flow. What
// it changes numerically is the pressure the particles carry: with T_ref the conduction profile
// of a layer heated from below the base state has no hydrostatic pressure at all, where with a
// uniform T_ref its pressure (Ra Pr/8 across a Rayleigh-Benard layer) acts on the particle
// arrangement like a background pressure (docs/heat-transfer.md).
// Units: g [m/s²], β [1/K], T [K] → a [m/s²]; G [K/m].
#include "sphase/core/simulation_config.hpp"
#include "sphase/core/types.hpp"

namespace sphase {

/// T_ref(x) = T_0 + G·x [K].
template <int D>
struct ReferenceTemperature {
  Real t0 = 0;      // [K]
  Vec<D> grad{};    // [K/m]
  SPHASE_INLINE Real at(const Vec<D>& x) const { return t0 + dot(grad, x); }
  /// The case's heat.reference_temperature and heat.reference_temperature_gradient.
  static ReferenceTemperature from(const HeatConfig& heat) {
    ReferenceTemperature r;
    r.t0 = heat.reference_temperature;
    for (int d = 0; d < D && static_cast<std::size_t>(d) < heat.reference_temperature_gradient.size(); ++d)
      r.grad[d] = heat.reference_temperature_gradient[static_cast<std::size_t>(d)];
    return r;
  }
};

struct BoussinesqBuoyancy {
  /// Factor on g of a particle at temperature T: (1 − β (T − T_ref)), or −β (T − T_ref) without
  /// the weight (weight = 1 or 0).
  SPHASE_INLINE static Real factor(Real weight, Real beta, Real T, Real T_ref) { return weight - beta * (T - T_ref); }
};

}  // namespace sphase
