#pragma once
// Gradient over density of a projection potential q (the gauge potential φ, or the density
// correction's ψ), in the difference form with the mean of 1/ρ across a pair that the pressure
// Poisson operator uses (physics/projection/pressure_poisson_cummins_rudman1999.hpp):
//   (∇q/ρ)_a = Σ_b V_b (q_b − q_a) κ_ab ∇_a W_ab,
//   κ_ab = ½(1/ρ_a + 1/ρ_b)   with the Hu & Adams (2006) pressure term,
//   κ_ab = 2/(ρ_a + ρ_b)       with the density-weighted term of Adami et al. (2012),
// walls: V_w, q_w of the fluid particle's phase (one value per wall particle and phase where the
// walls are per phase), κ = 1/ρ_a. It is exact for a linear q on a full support, and a constant
// added to q changes nothing, so a potential that accumulates over many steps (gauge) keeps its
// accuracy. Within one phase both means are 1/ρ.
// Units: q [Pa], V [m^D], ρ [kg/m³], ∇W [1/m^(D+1)] → [m/s²].
#include "sphase/core/pair_term.hpp"
#include "sphase/physics/projection/pressure_poisson_cummins_rudman1999.hpp"

namespace sphase {

struct PotentialGradient {
  /// Pair-loop term reading the potential from fluid field Q and the wall values from a table
  /// [wall * slots + slot], slot = the phase where slots > 1, else 0.
  template <int D, class Q>
  struct Term {
    using reads = FieldList<Q, fluid_field::vol, fluid_field::rho, fluid_field::phase>;
    using wall_reads = FieldList<wall_field::vol>;
    using sums = SumList<sum::potential_gradient>;
    const Real* wall_q = nullptr;  // [Pa]
    std::size_t slots = 1;
    bool harmonic = false;

    struct Particle { Real q, vol, rho; std::int32_t phase; };
    SPHASE_INLINE Particle particle(const FluidView<D, reads>& f, std::size_t i) const {
      return {f.template get<Q>(i), f.template get<fluid_field::vol>(i), f.template get<fluid_field::rho>(i),
              f.template get<fluid_field::phase>(i)};
    }
    SPHASE_INLINE PairSums<D, sums> pair(const Particle& a, const Particle& b, const PairGeometry<D>& g) const {
      const Vec<D> grad = g.grad();
      const Real s = PressurePoissonCumminsRudman1999::density_mean(a.rho, b.rho, harmonic), dq = b.q - a.q;
      // For b: V_a (q_a − q_b) κ ∇_b W_ba = V_a (q_b − q_a) κ ∇_a W_ab.
      return {Sums<D, sums>((b.vol * s * dq) * grad), Sums<D, sums>((a.vol * s * dq) * grad)};
    }
    SPHASE_INLINE Sums<D, sums> wall_pair(const Particle& a, const WallView<D, wall_reads>& w, std::size_t k,
                                          const PairGeometry<D>& g) const {
      const std::size_t slot = slots > 1 ? static_cast<std::size_t>(a.phase) : 0;
      return Sums<D, sums>((w.template get<wall_field::vol>(k) * (wall_q[k * slots + slot] - a.q) / a.rho) * g.grad());
    }
  };
};

}  // namespace sphase
