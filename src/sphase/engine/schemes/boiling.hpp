#pragma once
// Boiling and condensation between a liquid and its vapour (the paper's last section, eqs.
// 51-53 and its particle pushing; [boiling] in the case file), shared by the multiphase passes
// (engine/schemes/multiphase_passes.hpp) and run by the weakly compressible scheme:
//   - the interface pass (each evaluation, after the density): for every liquid particle with
//     band_min <= c̃ < band_max (at the interface), its conductance G = k S / φ (eq. 52) and the
//     unit normal into the vapour, −∇c/|∇c| (physics/phase_change/evaporation_szewc_pozorski.hpp);
//   - at the start of each step: the interface heat Q = m (H − H_sat)(1 − e^{−G Δt/(m c)}) taken
//     from each interface particle (its temperature relaxes to T_sat; with the saturated
//     interface, the default, Q = m (H − H_sat): it is back at T_sat) and added to its
//     evaporated mass M += Q / L; then the particle changes of the step, queued as one batch
//     (applied after the drift, with one list rebuild):
//       · M ≥ m_G (1 + ξ), ξ ∈ [−½, ½) from the particle's id: a vapour particle of mass m_G
//         appears along the normal, into the vapour, in
//         the largest gap between 0.5 dx and creation_distance, with the particle's velocity;
//         M −= m_G (one per particle and step).
//         Pushing (the paper): the liquid keeps its mass (an infinite reservoir). Mass
//         conserving: m_G is taken from the liquid particle, which moves back by
//         m_G d / m_l' (d the new particle's offset) so that the pair's centre of mass and
//         momentum are unchanged.
//       · M ≤ −m_G (1 + ξ) (condensation): the nearest vapour particle within the support is
//         absorbed; M += m_v. Mass conserving: the liquid particle takes its mass, momentum,
//         centre of mass and energy.
//       · mass conserving, m_l < merge_fraction × its lattice mass: the particle is merged
//         into its liquid neighbours within the support, each taking the share w_b = W_ab /
//         Σ W of its mass, momentum, energy, evaporated mass and centre of mass (so total mass,
//         momentum and the centre of mass are kept to round-off).
// Energy: E = Σ m H + Σ_vapour m (L + (c_l − c_v) T_sat) + L Σ_liquid M, so that liquid at
// T_sat turning into vapour at T_sat takes L per unit mass. A new vapour particle's specific
// enthalpy is H_l − (c_l − c_v) T_sat (c_v T_sat for a liquid at T_sat): E is conserved by
// every change of the mass-conserving model, and by the pushing model up to the energy the
// reservoir supplies (m_G H_l per particle created), which the tally records.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <tuple>
#include <vector>

#include "sphase/engine/pair_loop.hpp"
#include "sphase/engine/particle_system.hpp"
#include "sphase/physics/phase_change/evaporation_szewc_pozorski.hpp"

namespace sphase {

template <int D, class Kernel>
class Boiling {
 public:
  using VecD = Vec<D>;
  using System = ParticleSystem<D, Kernel>;
  using Term = EvaporationSzewcPozorski::InterfaceTerm<D, Kernel>;
  using Pass = PairPass<D, Pairs::Kept, Pairs::None, Term>;
  using Fields = FieldList<fluid_field::evaporated_mass, fluid_field::interface_conductance, fluid_field::vapour_normal,
                           fluid_field::T, fluid_field::H>;

  static FieldMask fluid_fields(const SimulationConfig& cfg) { return cfg.boiling.enabled ? Term::reads::mask | Fields::mask : 0; }

  Boiling(const SimulationConfig& cfg, const Kernel& kernel) : cfg_(cfg.boiling), kernel_(kernel), on_(cfg.boiling.enabled) {
    if (!on_) return;
    const PhaseConfig& l = cfg.phases[static_cast<std::size_t>(cfg_.liquid)];
    const PhaseConfig& v = cfg.phases[static_cast<std::size_t>(cfg_.vapour)];
    k_l_ = l.conductivity;
    c_l_ = l.heat_capacity;
    c_v_ = v.heat_capacity;
    rho_v_ = v.density;
    h_sat_ = c_l_ * cfg_.saturation_temperature;
    offset_ = (c_l_ - c_v_) * cfg_.saturation_temperature;
    rho_l_ = l.density;
    w_self_ = kernel.value(0);
    dx_ = cfg.dx;
  }

  /// After the particles are built (their volume still the lattice's): m_G, unless the case
  /// gives it, is the vapour's lattice mass ρ_v V, and a liquid particle merges below
  /// merge_fraction × ρ_l V.
  void start(const System& s) {
    if (!on_ || s.fluid.size() == 0) return;
    const Real volume = s.fluid.vol[0];
    m_g_ = cfg_.vapour_particle_mass > 0 ? cfg_.vapour_particle_mass : rho_v_ * volume;
    merge_mass_ = cfg_.merge_fraction * rho_l_ * volume;
  }

  bool on() const { return on_; }
  Real vapour_mass() const { return m_g_; }
  /// What diagnostics.csv reports of a boiling case: the energy E of the header [J] and the
  /// vapour's mass [kg] and volume [m^D] (per unit depth in 2-D).
  struct Summary { Real energy = 0, vapour_mass = 0, vapour_volume = 0; };
  static Summary summarise(const SimulationConfig& cfg, const FluidSet<D>& f) {
    const BoilingConfig& b = cfg.boiling;
    const Real c_l = cfg.phases[static_cast<std::size_t>(b.liquid)].heat_capacity;
    const Real offset = (c_l - cfg.phases[static_cast<std::size_t>(b.vapour)].heat_capacity) * b.saturation_temperature;
    Summary out;
    for (std::size_t i = 0; i < f.size(); ++i) {
      out.energy += f.mass[i] * f.H[i];
      if (f.phase[i] == b.vapour) {
        out.energy += f.mass[i] * (b.latent_heat + offset);
        out.vapour_mass += f.mass[i];
        out.vapour_volume += f.vol[i];
      }
      if (f.phase[i] == b.liquid) out.energy += b.latent_heat * f.evaporated_mass[i];
    }
    return out;
  }

  /// The interface pass over the kept pairs (every thread of the passes' parallel region).
  void interface_stage(System& s, const PairLoopContext<D, Kernel>& ctx) {
    FluidSet<D>& f = s.fluid;
    Pass pass;
    const Term term{kernel_, cfg_.liquid, cfg_.vapour, w_self_};
    pass.run(ctx, std::tuple<Term>{term}, [&](std::size_t i, const auto& sum) {
      f.interface_conductance[i] = 0;
      f.vapour_normal[i] = VecD{};
      if (f.phase[i] != cfg_.liquid) return;
      const Real c = EvaporationSzewcPozorski::smoothed_colour(sum.template get<sum::boiling_colour_weight>(),
                                                              sum.template get<sum::boiling_weight>());
      const VecD grad = sum.template get<sum::boiling_colour_gradient>();
      const Real g = norm(grad);
      if (c < cfg_.band_min || c >= cfg_.band_max || !(g > 0)) return;
      const Real phi = EvaporationSzewcPozorski::distance(sum.template get<sum::other_phase_distance>(),
                                                          sum.template get<sum::other_phase_weight>());
      f.interface_conductance[i] = EvaporationSzewcPozorski::conductance(k_l_, g, f.vol[i], phi);
      f.vapour_normal[i] = grad / -g;
    });
    #pragma omp atomic
    pairs_ += pass.pairs();
  }
  std::uint64_t take_pairs() {
    const std::uint64_t p = pairs_;
    pairs_ = 0;
    return p;
  }

  /// The start of a step of size s.dt: the interface heat, then the step's particle changes
  /// queued in s.pending (serial, in particle order: the same on any thread count).
  void begin_step(System& s) {
    if (!on_) return;
    SPHASE_REQUIRE(s.pending.empty(), "internal: boiling with particle changes already queued");
    FluidSet<D>& f = s.fluid;
    const std::size_t n = f.size();
    const Real dt = s.dt, L = cfg_.latent_heat;
    BoilingTally& tally = s.boiling;
    const bool saturated = cfg_.transfer == BoilingConfig::Transfer::Saturated;
    Real heat = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Real G = f.interface_conductance[i];
      if (!(G > 0)) continue;
      const Real Q = saturated ? f.mass[i] * (f.H[i] - h_sat_)
                               : EvaporationSzewcPozorski::interface_heat(f.mass[i], c_l_, G, f.H[i], h_sat_, dt);
      f.H[i] -= Q / f.mass[i];
      f.T[i] = f.H[i] / c_l_;
      f.evaporated_mass[i] += Q / L;
      heat += Q;
    }
    tally[BoilingTally::latent] += heat;
    tally[BoilingTally::rate] = heat / (L * dt);
    // The particle changes.
    auto& ch = s.pending;
    std::vector<std::uint8_t> remove;
    auto mark = [&](std::size_t i) {
      if (remove.empty()) remove.assign(n, 0);
      remove[i] = 1;
    };
    auto removed = [&](std::size_t i) { return !remove.empty() && remove[i] != 0; };
    const bool conserve = cfg_.model == BoilingConfig::Model::MassConserving;
    created_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      if (f.phase[i] != cfg_.liquid || removed(i)) continue;
      Real& M = f.evaporated_mass[i];
      const VecD offset = M >= threshold(f.id[i]) && norm2(f.vapour_normal[i]) > 0 ? placement(s, i) : VecD{};
      if (norm2(offset) > 0) {
        // A vapour particle in the largest gap along the normal (placed after the drift, in the edit).
        created_.push_back({i, offset, f.H[i] - offset_});
        ch.copy_from.push_back(i);
        M -= m_g_;
        tally[BoilingTally::created] += 1;
        tally[BoilingTally::mass_created] += m_g_;
        if (conserve) f.mass[i] -= m_g_;
        else tally[BoilingTally::reservoir] += m_g_ * f.H[i];
      } else if (M <= -threshold(f.id[i])) {
        // Condensation: the nearest vapour particle within the support.
        std::size_t j = n;
        Real best = std::numeric_limits<Real>::infinity();
        VecD rij{};
        s.fluid_cells.for_each_neighbor(f.x[i], f.x, s.support, [&](std::uint32_t b, const VecD& r, Real r2) {
          if (f.phase[b] == cfg_.vapour && !removed(b) && r2 < best) {
            best = r2;
            j = b;
            rij = r;  // x_i − x_j
          }
        });
        if (j < n) {
          mark(j);
          M += f.mass[j];
          tally[BoilingTally::absorbed] += 1;
          tally[BoilingTally::mass_absorbed] += f.mass[j];
          const Real e_j = f.mass[j] * (f.H[j] + offset_);  // its energy less the latent heat the liquid already took
          if (conserve) {
            const Real m = f.mass[i] + f.mass[j];
            f.x[i] -= (f.mass[j] / m) * rij;
            s.wrap_periodic(f.x[i]);
            f.v[i] = (f.mass[i] * f.v[i] + f.mass[j] * f.v[j]) / m;
            f.H[i] = (f.mass[i] * f.H[i] + e_j) / m;
            f.T[i] = f.H[i] / c_l_;
            f.mass[i] = m;
          } else {
            tally[BoilingTally::reservoir] -= e_j;
          }
        }
      }
      if (conserve && f.mass[i] < merge_mass_) merge(s, i, remove, mark);
    }
    // A particle removed after the drift takes no heat in this step's first half kick (its
    // energy was counted when it was absorbed or merged); the masses changed: the first half
    // kick's heat Σ m dH/dt with the new ones.
    const bool removals = !remove.empty();
    if (removals)
      for (std::size_t i = 0; i < n; ++i)
        if (remove[i]) f.dHdt[i] = 0;
    if (removals) ch.remove = std::move(remove);
    if (removals || (conserve && !ch.copy_from.empty())) s.heat_rate = s.sum_heat_rate();
    if (ch.copy_from.empty()) return;
    ch.edit = [this, conserve, &s](FluidSet<D>& fl, std::size_t k, std::size_t idx) {
      const Created& c = created_[k];
      const std::size_t src = c.from;
      fl.phase[idx] = cfg_.vapour;
      fl.mass[idx] = m_g_;
      fl.x[idx] = fl.x[src] + c.offset;
      s.wrap_periodic(fl.x[idx]);
      if (conserve) {  // the pair's centre of mass where the liquid particle was
        fl.x[src] -= (m_g_ / fl.mass[src]) * c.offset;
        s.wrap_periodic(fl.x[src]);
      }
      fl.rho[idx] = rho_v_;
      fl.vol[idx] = m_g_ / rho_v_;
      fl.H[idx] = c.enthalpy;
      fl.T[idx] = c.enthalpy / c_v_;
      fl.evaporated_mass[idx] = 0;
      fl.interface_conductance[idx] = 0;
      fl.vapour_normal[idx] = VecD{};
    };
  }

 private:
  // The particle's threshold m_G (1 + ξ), ξ ∈ [−½, ½) from its id (the fractional part of
  // id × the golden ratio): the particles of a plane interface accumulate alike and would
  // otherwise create a whole row of vapour in one step, a volume impulse that rings the liquid.
  Real threshold(std::int64_t id) const {
    const double xi = std::fmod(static_cast<double>(id) * 0.6180339887498949, 1.0) - 0.5;
    return m_g_ * (1 + xi);
  }

  struct Created { std::size_t from; VecD offset; Real enthalpy; };  // offset: from the liquid particle

  // Where the vapour particle of liquid particle i appears: along its normal into the vapour, at
  // the distance d ∈ {0.5, 0.75, …, creation_distance} dx whose point is farthest from every
  // particle within the support and from the step's earlier new particles (the nearest d of
  // equal ones), so that it takes a gap rather than a place already held.
  VecD placement(const System& s, std::size_t i) const {
    const FluidSet<D>& f = s.fluid;
    const VecD n = f.vapour_normal[i];
    VecD best{};
    Real best_gap = -1;
    for (Real d = 0.5; d <= cfg_.creation_distance + 1e-9; d += 0.25) {
      VecD p = f.x[i] + (d * dx_) * n;
      s.wrap_periodic(p);
      bool inside = true;  // within the domain (walls are outside it)
      for (int a = 0; a < D; ++a) inside = inside && (s.box.periodic[a] || (p[a] > s.box.lo[a] && p[a] < s.box.hi[a]));
      if (!inside) break;
      Real gap2 = std::numeric_limits<Real>::infinity();
      s.fluid_cells.for_each_neighbor(p, f.x, s.support, [&](std::uint32_t, const VecD&, Real r2) { gap2 = std::min(gap2, r2); });
      s.wall_cells.for_each_neighbor(p, s.walls.x, s.support, [&](std::uint32_t, const VecD&, Real r2) { gap2 = std::min(gap2, r2); });
      for (const Created& c : created_) gap2 = std::min(gap2, norm2(s.box.min_image(f.x[c.from] + c.offset - p)));
      if (gap2 > best_gap * (1 + 1e-12)) {
        best_gap = gap2;
        best = (d * dx_) * n;
      }
    }
    return best_gap > 0 ? best : VecD{};  // 0: no place inside the domain
  }

  // Merges liquid particle i into its liquid neighbours within the support (mass-conserving model).
  template <class Mark>
  void merge(System& s, std::size_t i, const std::vector<std::uint8_t>& remove, Mark&& mark) {
    FluidSet<D>& f = s.fluid;
    std::vector<std::pair<std::uint32_t, Real>> nb;
    std::vector<VecD> rs;
    Real wsum = 0;
    s.fluid_cells.for_each_neighbor(f.x[i], f.x, s.support, [&](std::uint32_t b, const VecD& r, Real r2) {
      if (b == i || f.phase[b] != cfg_.liquid || (!remove.empty() && remove[b])) return;
      const Real w = kernel_.value(std::sqrt(r2));
      if (!(w > 0)) return;
      nb.push_back({b, w});
      rs.push_back(r);  // x_i − x_b
      wsum += w;
    });
    if (nb.empty()) return;  // an isolated liquid particle keeps its mass
    const Real m = f.mass[i];
    for (std::size_t k = 0; k < nb.size(); ++k) {
      const std::size_t b = nb[k].first;
      const Real dm = m * nb[k].second / wsum, mb = f.mass[b] + dm;
      f.x[b] += (dm / mb) * rs[k];
      s.wrap_periodic(f.x[b]);
      f.v[b] = (f.mass[b] * f.v[b] + dm * f.v[i]) / mb;
      f.H[b] = (f.mass[b] * f.H[b] + dm * f.H[i]) / mb;
      f.T[b] = f.H[b] / c_l_;
      f.evaporated_mass[b] += f.evaporated_mass[i] * nb[k].second / wsum;
      f.mass[b] = mb;
    }
    mark(i);
    s.boiling[BoilingTally::merged] += 1;
  }

  BoilingConfig cfg_{};
  Kernel kernel_{1};
  bool on_ = false;
  Real k_l_ = 0, c_l_ = 1, c_v_ = 1, rho_v_ = 1, rho_l_ = 1, h_sat_ = 0, offset_ = 0, m_g_ = 0, merge_mass_ = 0, w_self_ = 0, dx_ = 1;
  std::vector<Created> created_;  // the creations of the step, in the order of s.pending.copy_from
  std::uint64_t pairs_ = 0;
};

}  // namespace sphase
