#pragma once
// Non-Boussinesq buoyancy of Szewc, Pozorski & Tanière (2011), Int. J. Heat Mass Transfer
// 54:4807 (the formulation the paper compares against in its Fig. 8), as read here: each
// particle keeps its mass, and its reference density follows its temperature,
//   ρ0_a = ρ0 (1 − β (T_a − T_ref)),
// in the equation of state p_a = p0 [(ρ_a/ρ0_a)^γ − 1] + p_bg. A warmer particle then needs a
// larger volume (smaller number density) for the same pressure; under the full weight m g the
// multiphase pressure term (eq. 15) lifts it. No Boussinesq source is added, and the density
// and weight differences are not linearised, so the formulation holds for large β ΔT too.
// Units: ρ0 [kg/m³], β [1/K], T [K].
#include "sphase/core/types.hpp"
#include "sphase/physics/eos/tait.hpp"

namespace sphase {

struct ThermalReferenceDensitySzewc2011 {
  /// Reference density scale s = ρ0_a/ρ0 = 1 − β (T − T_ref) [-].
  SPHASE_INLINE static Real scale(Real beta, Real T, Real T_ref) { return 1 - beta * (T - T_ref); }
  /// Pressure of a particle of density ρ at temperature T: the phase's Tait law with ρ0 s.
  SPHASE_INLINE static Real pressure(const TaitEos& eos, Real rho, Real beta, Real T, Real T_ref) {
    return eos.pressure(rho / scale(beta, T, T_ref));
  }
};

}  // namespace sphase
