#pragma once
// Pressure Poisson equation of the projection method (Cummins & Rudman 1999, J. Comput. Phys.
// 152:584), in the multiphase form: for every fluid particle a,
//   ∇·(∇p/ρ)_a = ∇·u*_a / Δt,
// with the divergence of the predicted velocity u* in the form of the continuity equation
// (physics/density/continuity_colagrossi2003.hpp, paper eq. 11),
//   ∇·u*_a = −Σ_b V_b u*_ab · ∇_a W_ab   (walls: u_b = the wall velocity),
// and the Laplacian in the compact pair form of Morris et al. (1997) / Cummins & Rudman,
//   V_a ∇·(∇p/ρ)_a ≈ −Σ_b K_ab (p_a − p_b),
//   K_ab = −V_a V_b 2κ_ab F_ab r_ab² / (r_ab² + η²),  F = (dW/dr)/r ≤ 0,  η² = 1e-4 h²,
// with the mean κ_ab of 1/ρ across a pair that the pressure term applying p implies:
// - with the Hu & Adams term (paper eq. 15, physics/pressure/pressure_hu_adams2006.hpp) the
//   arithmetic mean ½(1/ρ_a + 1/ρ_b): its pair force F_ab changes u_a by F_ab/m_a and u_b by
//   −F_ab/m_b, so the pair's own share of ∇·Δu scales with 1/m_a + 1/m_b. With the harmonic
//   mean under this term the projection over-corrects a gas particle next to a liquid by about
//   ρ_l/(2 ρ_g), and a gas–liquid tank at density ratio 1000 blew up within 3 steps (measured).
// - with the density-weighted term (Adami et al. 2012, pressure_density_weighted_adami2012.hpp)
//   the harmonic mean 2/(ρ_a + ρ_b): that term is, exactly, the difference form
//     −Σ_b V_b 2/(ρ_a + ρ_b) (p_b − p_a) ∇_a W_ab  (for V_a = V_b = V)
//   plus −(2V/ρ_a) p_a Σ_b ∇_a W_ab, which vanishes on a full support; and 2/(ρ_a + ρ_b) is
//   the face value of 1/ρ that keeps the flux (1/ρ) ∂p/∂n continuous: for the hydrostatic
//   pressure of a liquid under a gas (slopes ρ_l g and ρ_g g) a pair whose midpoint lies on
//   the interface then carries the flux g of the pairs on either side.
//   The arithmetic mean, dominated by 1/ρ_g, ties the liquid's top rows to the gas's pressure.
// Within one phase both are 1/ρ.
// Multiplied by V_a the rows are symmetric in the fluid pairs (K_ab = K_ba). A wall particle w
// enters with its lattice volume and the fluid particle's density (K_aw with ρ_w = ρ_a), and
// its pressure is an unknown of its own row (boundary/wall_adami2012.hpp):
//   Σ_f W_wf (p_w − p_f) = Σ_f ρ_f φ_f (g · r_wf) W_wf,
// the Neumann condition of the pressure at a fixed wall with the body force g φ_f. With the
// density-weighted term the walls are per phase, as in WCSPH: a wall particle has one unknown
// per phase among its fluid neighbours, whose row sums over that phase's neighbours only, and a
// fluid particle pairs with the unknown of its own phase (one wall pressure for all phases puts
// the liquid's head ρ_l g Δy on the gas beside a wall, an acceleration of ~ρ_l/ρ_g · g).
// The row of particle a then reads
//   Σ_b K_ab (p_a − p_b) = −V_a ∇·u*_a / Δt = V_a Σ_b V_b u*_ab·∇_a W_ab / Δt.
// Units: V [m^D], ρ [kg/m³], F [1/m^(D+2)], K [m^(D−2) m³/kg], p [Pa], u [m/s], Δt [s].
#include "sphase/core/types.hpp"

namespace sphase {

struct PressurePoissonCumminsRudman1999 {
  /// κ_ab, the mean of 1/ρ across a pair [m³/kg]; harmonic: the density-weighted pressure
  /// term's mean, else the Hu & Adams term's (see above).
  SPHASE_INLINE static Real density_mean(Real rho_a, Real rho_b, bool harmonic) {
    return harmonic ? 2 / (rho_a + rho_b) : 0.5 * (1 / rho_a + 1 / rho_b);
  }
  /// K_ab of a fluid pair.
  SPHASE_INLINE static Real pair_coefficient(Real vol_a, Real vol_b, Real rho_a, Real rho_b, Real f, Real r2, Real eta2,
                                             bool harmonic = false) {
    return -vol_a * vol_b * (2 * density_mean(rho_a, rho_b, harmonic)) * f * r2 / (r2 + eta2);
  }
  /// K_aw of a fluid–wall pair (the wall takes the fluid particle's density).
  SPHASE_INLINE static Real wall_coefficient(Real vol_a, Real vol_w, Real rho_a, Real f, Real r2, Real eta2) {
    return -2 * vol_a * vol_w * f * r2 / (rho_a * (r2 + eta2));
  }
  /// Right-hand side of particle a's row from Σ_b V_b u*_ab·∇_a W_ab (the continuity sum, 1/s).
  SPHASE_INLINE static Real divergence_source(Real vol_a, Real continuity_sum, Real dt) { return vol_a * continuity_sum / dt; }
};

/// Density correction of Szewc, Pozorski & Minier (2012), as read here: after the velocity
/// projection and the drift, the summation density ρ* of the new positions (eq. 14) differs
/// from ρ0 by the error that velocity-only projection accumulates. A second Poisson equation
///   Δt² ∇·(∇ψ/ρ)_a = (ρ0_a − ρ*_a) / ρ0_a,
/// with the same operator and Neumann walls (no body force), gives the shift
///   δx_a = −Δt² (∇ψ/ρ)_a,
/// which changes the density by δρ/ρ = −∇·δx = (ρ0 − ρ*)/ρ0 to first order: the particles move
/// back to the reference density (their velocity is kept: engine/schemes/isph_projection.hpp).
struct DensityCorrectionSzewc2012 {
  /// Right-hand side of particle a's row (the operator's rows are −V_a ∇·(∇ψ/ρ)).
  SPHASE_INLINE static Real source(Real vol_a, Real rho_star, Real rho0, Real dt) {
    return -vol_a * (rho0 - rho_star) / (rho0 * dt * dt);
  }
};

}  // namespace sphase
