#pragma once
// Plain description of a run, filled from a case file (io/case_config) and consumed by the solver.
// Everything is in SI-like consistent units chosen by the case.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "sphase/core/types.hpp"

namespace sphase {

enum class BoundaryKind { NoSlip, FreeSlip, Periodic, Open };
enum class KernelKind { WendlandC2, WendlandC4, CubicSpline };
enum class DensityMethod { Summation, Continuity };
enum class PressureTerm { HuAdams2006, DensityWeighted, Difference };
/// The viscous force: the pairwise term of Hu & Adams (2006) alone, or with the part of the
/// Newtonian stress it leaves out at a viscosity jump (physics/viscosity/viscosity_jump_stress.hpp).
enum class ViscousTerm { HuAdams2006, FullStress };
/// How incompressibility is enforced: the weakly compressible scheme (equation of state), or a
/// projection (engine/schemes/isph_projection.hpp): pressure projection (Cummins & Rudman 1999)
/// or its gauge form (E & Liu 2003, as compared in Szewc, Pozorski & Minier 2012).
enum class SchemeKind { WcsphHuAdams2006, ProjectionPps, ProjectionGps };

/// Settings of the projection schemes.
struct ProjectionConfig {
  bool density_correction = false;       // a second projection that moves particles back to ρ0 (Szewc et al. 2012)
  Real pressure_filter = 0.05;           // GPS: θ of the same-phase filter of the accumulated pressure (physics/projection/pressure_filter_same_phase.hpp)
  std::string solver = "bicgstab_ilut";  // linear/sparse_solver.hpp method name
  Real tolerance = 1e-8;                 // relative residual of the Poisson solves [-]
  int max_iterations = 1000;             // Krylov iterations at most per solve
  double ilut_drop = 1e-3;               // ILUT drop tolerance [-]
  int ilut_fill = 4;                     // ILUT fill factor [-]
  int preconditioner_reuse = 1;          // solves that may share one preconditioner (1: restarts are bit for bit)
  double amg_strong_threshold = 0.25;    // BoomerAMG strength-of-connection threshold [-]
};

/// Most phases a case may define.
inline constexpr std::size_t kMaxPhases = 8;

struct PhaseConfig {
  std::string name;
  Real density = 1;      // reference density ρ0 [kg/m³]
  Real viscosity = 0;    // dynamic viscosity μ [Pa s]
  Real gamma = 7;        // Tait exponent [-]
  // Heat transfer (used when the case has a [heat] table).
  Real conductivity = 0;   // thermal conductivity k [W/(m K)]
  Real heat_capacity = 1;  // specific heat c [J/(kg K)]
  Real expansion = 0;      // thermal expansion coefficient β [1/K]
  // A viscosity that follows the temperature (with [heat]): μ(T) piecewise linear through the
  // points (law_temperature[k], law_viscosity[k]), constant beyond the ends; empty: μ = viscosity.
  std::vector<Real> law_temperature{}, law_viscosity{};  // [K], [Pa s]
  bool viscosity_follows_temperature() const { return !law_viscosity.empty(); }
  // A conductivity that follows the temperature, k(T), the same way; empty: k = conductivity.
  std::vector<Real> k_law_temperature{}, k_law_conductivity{};  // [K], [W/(m K)]
  bool conductivity_follows_temperature() const { return !k_law_conductivity.empty(); }
  // Melting and solidification (physics/heat/enthalpy_law_cleary2006.hpp): latent heat L > 0 between
  // the solidus and liquidus (equal: isothermal); the solid's conductivity (the liquid's is
  // `conductivity`), k = k_s + f_l (k_l − k_s) by the liquid fraction.
  Real latent_heat = 0;  // [J/kg]; 0: no phase change
  Real solidus = 0, liquidus = 0;  // [K]
  Real conductivity_solid = 0;     // [W/(m K)]
  Real heat_capacity_solid = 1;    // the solid's c_s [J/(kg K)] (`heat_capacity` is the liquid's); the mushy range mixes them by f_l
  // The solid in a flow (not conduction-only): a viscous pseudo-fluid of viscosity_solid
  // (physics/material/viscosity_pseudo_fluid_solid.hpp; `viscosity` is the liquid's), or
  // frozen particles held in place as walls (physics/boundary/frozen_solid_adami2012.hpp).
  enum class SolidTreatment { None, PseudoFluid, Frozen };
  SolidTreatment solid_treatment = SolidTreatment::None;
  Real viscosity_solid = 0;  // [Pa s]
  bool changes_phase() const { return latent_heat > 0; }
  bool solid_is_pseudo_fluid() const { return changes_phase() && solid_treatment == SolidTreatment::PseudoFluid; }
  bool solid_freezes() const { return changes_phase() && solid_treatment == SolidTreatment::Frozen; }
};

/// Thermal condition of one wall side (beside its flow condition).
struct ThermalWallConfig {
  enum class Kind { Adiabatic, Temperature, HeatFlux };
  Kind kind = Kind::Adiabatic;
  std::string temperature;  // Temperature: a number or an expression of x, y, z, t [K]
  Real heat_flux = 0;       // HeatFlux: heat flux into the fluid [W/m²]
  std::string where;        // the key in the case file, for errors found after it is read
};

/// Heat transfer: conduction (paper eq. 19), thermal walls, buoyancy.
struct HeatConfig {
  enum class Buoyancy { None, Boussinesq, ReferenceDensity };
  /// physics/heat/conduction_cleary_monaghan1999.hpp, or with its first-order correction (_corrected.hpp).
  enum class Conduction { ClearyMonaghan1999, ClearyMonaghan1999Corrected };
  bool enabled = false;
  Buoyancy buoyancy = Buoyancy::None;
  Real reference_temperature = 0;      // T_ref of the buoyancy terms [K] (at the origin with a gradient)
  std::vector<Real> reference_temperature_gradient;  // ∇T_ref along g (Boussinesq only), empty: uniform [K/m]
  std::string initial_temperature = "0";  // a number or an expression of x, y, z [K]
  std::string initial_temperature_where = "heat.initial_temperature";  // the key in the case file, for errors found on the particles
  bool conduction_only = false;        // particles do not move: only the heat equation (solids)
  Conduction conduction = Conduction::ClearyMonaghan1999;
  bool weight = true;                  // Boussinesq: keep the uniform weight g in the momentum equation
  Real rayleigh = 0, prandtl = 0;      // > 0: the case is in the non-dimensional form of eqs. 37-40
  std::array<std::array<ThermalWallConfig, 2>, 3> walls{};  // [axis][0 = min side, 1 = max side]
};

/// A region of the domain filled with one phase; later regions override earlier ones.
struct RegionConfig {
  enum class Shape { Box, Ball, Below, Above, Inside, Union };
  Shape shape = Shape::Box;
  int phase = 0;                       // index into SimulationConfig::phases (unused for parts)
  std::vector<Real> min, max;          // Box [m]
  std::vector<Real> centre;            // Ball (circle in 2-D, sphere in 3-D) [m]
  Real radius = 0;                     // Ball [m]
  std::string height;                  // Below/Above: vertical coordinate of the surface, f(x) or f(x, y)
  std::string surface;                 // Inside: a level-set function f(x, y[, z]); the region is where f <= 0
  std::vector<RegionConfig> parts;     // Union
  std::string temperature;             // initial temperature here (a number or an expression of x, y, z); "": the default [K]
  std::string temperature_where;       // the key in the case file, for errors found on the particles
  std::vector<std::string> velocity;   // initial velocity here, one number or expression of x, y, z per axis; empty: at rest [m/s]
  std::string velocity_where;
};

/// Surface tension between two phases (paper eqs. 25-28).
enum class SurfaceTensionModel { CsfMorris2000, CapillaryStressHuAdams2006 };
struct SurfaceTensionConfig {
  int phase_a = 0, phase_b = 1;  // colour 1 in phase_a, 0 in phase_b
  Real coefficient = 0;          // σ [N/m]
};

/// Boiling and condensation between a liquid and its vapour (paper eqs. 51-53,
/// physics/phase_change/evaporation_szewc_pozorski.hpp, engine/schemes/boiling.hpp): the liquid
/// particles at the interface take the heat conducted to them as interphase mass
/// (ṁ = q̇/L) and create vapour particles of mass m_G where it reaches m_G.
struct BoilingConfig {
  enum class Model { Pushing, MassConserving };
  bool enabled = false;
  int liquid = 0, vapour = 1;       // phase indices
  Real saturation_temperature = 0;  // T_sat of the pair [K]
  Real latent_heat = 0;             // enthalpy of vaporisation L [J/kg]
  Model model = Model::Pushing;
  // The interface heat: every liquid particle at the interface held at T_sat (the heat
  // conducted to it evaporates; the limit G → ∞ of eq. 52), or eq. 52's conductance G = k S / φ.
  enum class Transfer { Saturated, Conductance };
  Transfer transfer = Transfer::Saturated;     // the paper's pushing (the liquid an infinite reservoir) or its mass-conserving successor
  Real band_min = 0, band_max = 0.85;  // a liquid particle with band_min <= c~ < band_max is at the interface [-]
  Real vapour_particle_mass = 0;    // m_G [kg] (per unit depth in 2-D); 0: the vapour's lattice mass ρ_v V
  Real creation_distance = 1.5;     // a new vapour particle appears along the normal at 0.5 dx to this, in the largest gap [dx]
  Real merge_fraction = 0.5;        // mass-conserving: a liquid particle below this share of its lattice mass merges into its neighbours [-]
};

/// Particle shifting: none, or Fickian (physics/shifting/particle_shifting_lind2012.hpp).
enum class ShiftingKind { None, Fickian };

struct SimulationConfig {
  std::string name = "case";
  int dim = 2;
  std::vector<Real> domain_min, domain_max;             // [m]
  std::array<std::array<BoundaryKind, 2>, 3> boundary{};  // [axis][0 = min side, 1 = max side]

  Real dx = 0;          // particle spacing [m]
  Real h_over_dx = 1.5; // smoothing length / spacing [-]
  KernelKind kernel = KernelKind::WendlandC2;
  DensityMethod density = DensityMethod::Summation;
  PressureTerm pressure_term = PressureTerm::HuAdams2006;
  ViscousTerm viscous_term = ViscousTerm::HuAdams2006;
  SchemeKind scheme = SchemeKind::WcsphHuAdams2006;
  ProjectionConfig projection;
  bool projection_scheme() const { return scheme != SchemeKind::WcsphHuAdams2006; }
  ShiftingKind shifting = ShiftingKind::None;  // particle shifting (Lind et al. 2012)
  Real shifting_coefficient = 2;  // A of D = A h U Δt [-]
  Real neighbor_skin = 0.15;  // Verlet-list skin as a fraction of the kernel support [-]

  std::vector<PhaseConfig> phases;
  int reference_phase = 0;       // phase whose sound speed is given
  Real sound_speed = 0;          // sound speed of the reference phase [m/s] (sets p0)
  Real background_pressure = 0;  // [Pa]
  Real interface_sharpness = 0;  // ε of the interface-sharpness force (paper eq. 29); 0: off [-]
  HeatConfig heat;
  BoilingConfig boiling;
  enum class SharpnessModel { Grenier2009, DasDas2009 };
  SharpnessModel sharpness_model = SharpnessModel::Grenier2009;  // eq. (29), or the force of eq. (30) (ε in N m)
  std::vector<SurfaceTensionConfig> surface_tension;  // per phase pair; empty: off
  SurfaceTensionModel surface_tension_model = SurfaceTensionModel::CsfMorris2000;
  Real normal_threshold = 0.01;  // ε of the Morris (2000) criterion |n| > ε/h for a reliable normal [-]
  bool has_surface_tension() const {
    for (const auto& st : surface_tension)
      if (st.coefficient > 0) return true;
    return false;
  }

  std::vector<Real> gravity;     // [m/s²]
  Real gravity_ramp_time = 0;    // [s]
  bool hydrostatic_start = false;  // initial density from the weight of the column above (else ρ0)
  bool equilibrium_start = false;  // enclosed drops and bubbles at their surroundings' pressure + Laplace jump (cases/laplace_equilibrium_initial_state.hpp)

  std::vector<RegionConfig> regions;

  Real t_end = 1;
  Real cfl = 0.25, viscous_factor = 0.125, force_factor = 0.25;
  Real thermal_factor = 0.125;     // thermal limit dt <= factor · ρ c h² / k [-]
  Real steady_tolerance = 0;       // > 0: end the run at a steady state (run/runner.hpp) [-]
  Real steady_window = 0;          // averaging window of the steady-state test [s]
  Real dt_max = 0;                 // 0: no limit [s]
  long max_steps = 0;              // 0: no limit
  Real damping_until = 0;          // settling: add −damping_rate·u to the acceleration while t < this [s]
  Real damping_rate = 0;           // [1/s]

  Real output_interval = 0.1;      // [s]
  std::vector<std::string> output_fields{"velocity", "pressure", "density", "phase"};
  Real diagnostics_interval = 0;   // 0: same as the output interval [s]
  Real checkpoint_interval = 0;    // 0: checkpoints only on Ctrl-C and at the end [s]
  Real checkpoint_wall_interval = 0;  // also a checkpoint after this much wall-clock time; 0: off [s]
  bool write_vtk = true;

  Real max_density_deviation = 0.5;   // stop when |ρ/ρ0 − 1| exceeds this [-]
  Real dt_collapse_factor = 1e-4;     // stop when dt < factor · initial dt [-]


  Real support() const { return 2 * h_over_dx * dx; }
};

}  // namespace sphase
