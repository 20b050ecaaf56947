#pragma once
// Interphase mass transfer at a liquid-vapour interface (Szewc & Pozorski, eqs. 51-53):
//   ṁ = q̇ / L                                    (51)
//   q̇ = k (T_L − T_sat) S / φ                     (52; printed as k (T_sat − T_L) S / (L φ),
//                                                  whose sign makes a superheated liquid condense)
//   φ = Σ_{b ∉ phase(a)} V_b |r_ab| W_ab / Σ_{b ∉ phase(a)} V_b W_ab   (53, normalised: printed
//                                                  without the denominator it is a length times
//                                                  a kernel sum, not a distance)
// for a liquid particle a at the interface: T_L its temperature, k the liquid's conductivity,
// φ its mean distance to the vapour, S = |∇c|_a V_a the interface area it represents (c the
// colour, 1 in the liquid and 0 in the vapour; ∫ |∇c| dV is the interface area), and
//   ∇c_a = Σ_b (c_b − c_a) ∇_a W_ab V_b.
// Units: k [W/(m K)], S [m^(D−1)], φ [m], so G = k S / φ is a conductance [W/K] (per unit depth
// in 2-D) and q̇ = G (T_L − T_sat) a heat rate [W]; L [J/kg], ṁ [kg/s].
// The heat q̇ leaves the particle (the paper does not say; without it a superheated liquid would
// boil without cooling, at a rate that grows as 1/φ under refinement): over a step Δt
//   m c dT_L/dt = −G (T_L − T_sat)  ⇒  Q = m c (T_L − T_sat) (1 − exp(−G Δt / (m c)))  [J],
// taken exactly (stable for any Δt), and Q / L is the mass the particle evaporates. A subcooled
// particle (T_L < T_sat) takes heat from the interface: Q < 0 is condensation.
#include <cmath>
#include <cstdint>

#include "sphase/core/pair_term.hpp"

namespace sphase {

namespace sum {
/// Σ_b c_b W_ab and Σ_b W_ab over the particles of the liquid-vapour pair (self included) [1/m^D].
struct boiling_colour_weight { template <int D> using type = Real; static constexpr std::string_view name = "boiling_colour_weight"; };
struct boiling_weight { template <int D> using type = Real; static constexpr std::string_view name = "boiling_weight"; };
/// Σ_b (c_b − c_a) ∇_a W_ab V_b, the colour gradient [1/m].
struct boiling_colour_gradient { template <int D> using type = Vec<D>; static constexpr std::string_view name = "boiling_colour_gradient"; };
/// Σ_{b of the other phase of the pair} V_b |r_ab| W_ab [m] and Σ V_b W_ab [-] (eq. 53 and its normalisation).
struct other_phase_distance { template <int D> using type = Real; static constexpr std::string_view name = "other_phase_distance"; };
struct other_phase_weight { template <int D> using type = Real; static constexpr std::string_view name = "other_phase_weight"; };
}  // namespace sum

struct EvaporationSzewcPozorski {
  /// Smoothed colour c̃ = Σ c_b W_ab / Σ W_ab (eq. 25) [-]; 1 away from the vapour.
  static Real smoothed_colour(Real colour_weight, Real weight) { return weight > 0 ? colour_weight / weight : Real(1); }
  /// φ of eq. (53), normalised [m]; 0 without a neighbour of the other phase.
  static Real distance(Real moment, Real weight) { return weight > 0 ? moment / weight : Real(0); }
  /// G = k S / φ with S = |∇c| V (eq. 52) [W/K]; 0 where φ is 0.
  static Real conductance(Real k, Real grad_c_norm, Real volume, Real phi) { return phi > 0 ? k * grad_c_norm * volume / phi : Real(0); }
  /// The heat the interface takes from the particle over dt [J] (eq. 52 integrated exactly):
  /// m (H − H_sat)(1 − exp(−G dt / (m c))), H − H_sat = c (T − T_sat).
  static Real interface_heat(Real m, Real c, Real G, Real H, Real H_sat, Real dt) {
    return m * (H - H_sat) * -std::expm1(-G * dt / (m * c));
  }

  /// Pair-loop term over the kept fluid pairs: the colour sums, the colour gradient and the
  /// moments of eq. (53) of every particle of the liquid-vapour pair.
  template <int D, class Kernel>
  struct InterfaceTerm {
    using reads = FieldList<fluid_field::phase, fluid_field::vol>;
    using sums = SumList<sum::boiling_colour_weight, sum::boiling_weight, sum::boiling_colour_gradient, sum::other_phase_distance,
                         sum::other_phase_weight>;
    Kernel kernel;        // W of the pair (the kept pairs carry only (dW/dr)/r)
    std::int32_t liquid;  // c = 1
    std::int32_t vapour;  // c = 0
    Real w_self;          // W(0) [1/m^D]

    struct Particle { Real c, in, vol; };  // colour, 1 for a particle of the pair's phases, V
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      const std::int32_t ph = f.template get<fluid_field::phase>(i);
      return {ph == liquid ? Real(1) : Real(0), ph == liquid || ph == vapour ? Real(1) : Real(0), f.template get<fluid_field::vol>(i)};
    }
    SPHASE_INLINE Sums<D, sums> self(const Particle& a) const { return Sums<D, sums>(a.c * w_self, a.in * w_self, Vec<D>{}, 0, 0); }
    // ∇_b W_ba = −∇_a W_ab, so b's gradient gets (c_a − c_b)(−∇_a W_ab) V_a = (c_b − c_a) ∇_a W_ab V_a.
    SPHASE_INLINE PairSums<D, sums> pair(const Particle& a, const Particle& b, const PairGeometry<D>& g) const {
      const Real both = a.in * b.in;
      const Real r = std::sqrt(g.r2);
      const Real w = both > 0 ? kernel.value(r) : Real(0);
      const Vec<D> dg = (both * (b.c - a.c)) * g.grad();
      const Real other = both * (a.c != b.c ? Real(1) : Real(0));
      return {Sums<D, sums>(b.c * w, b.in * w, b.vol * dg, other * b.vol * r * w, other * b.vol * w),
              Sums<D, sums>(a.c * w, a.in * w, a.vol * dg, other * a.vol * r * w, other * a.vol * w)};
    }
  };
};

}  // namespace sphase
