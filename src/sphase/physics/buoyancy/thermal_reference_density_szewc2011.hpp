#pragma once
// Non-Boussinesq buoyancy of Szewc, Pozorski & Tanière (2011), Int. J. Heat Mass Transfer
// 54:4807 (the formulation the paper compares against in its Fig. 8), as read here: each
// particle keeps its mass, and its reference density follows its temperature,
//   ρ0_a = ρ0 (1 − β (T_a − T_ref)),
// in the equation of state p_a = p0 [(ρ_a/ρ0_a)^γ − 1] + p_bg. A warmer particle then needs a
// larger volume (smaller number density) for the same pressure; under the full weight m g the
// multiphase pressure term (eq. 15) lifts it. No Boussinesq source is added, and the density
// and weight differences are not linearised, so the formulation holds for large β ΔT too.
//
// Without the weight (heat.weight = false) the hydrostatic pressure p_h of the reference
// density, ∇p_h = ρ0 g, is split off the pressure: the equation of state gives p − p_h, the
// pressure term acts on that deviation, and the part −∇p_h/ρ_a of the pressure term is applied
// exactly, so that the body force becomes
//   a_body = g − ρ0 g / ρ_a = g (1 − ρ0/ρ_a),
// the non-linearised buoyancy of the particle's own density (ρ_a = m_a σ_a follows T through the
// reference density). The discretisation error of the SPH pressure gradient then acts on the
// dynamic pressure alone, not on a hydrostatic head ρ0 g L many times the buoyancy, and the sound
// speed only has to cover the flow speeds (the liquid is incompressible with respect to its
// hydrostatic pressure, as in the low-Mach-number form). Walls (Adami et al. 2012) extrapolate the
// deviation with the same body force: Σ_f (ρ_f − ρ0) g·r_wf W_wf.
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
  /// Factor on g of a particle of density ρ when the weight of ρ_bal is split off with its
  /// hydrostatic pressure: 1 − ρ_bal/ρ [-] (ρ_bal = 0: the full weight, factor 1).
  SPHASE_INLINE static Real body_factor(Real rho_balanced, Real rho) { return 1 - rho_balanced / rho; }
};

}  // namespace sphase
