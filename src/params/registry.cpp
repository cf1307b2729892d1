// The table of every run-time parameter. To add a key, append a Spec to the group it belongs to
// (or add a group and list it in registry()); docs/parameters.md and --print-params follow.
#include "psph/params/registry.hpp"

#include <fmt/format.h>

#include "psph/gravity/opening_criterion.hpp"
#include "psph/gravity/softening.hpp"
#include "psph/hydro/hydro_config.hpp"
#include "psph/hydro/injection_shape.hpp"
#include "psph/io/snapshot_format.hpp"
#include "psph/kernels/kernel.hpp"

namespace psph::params {
namespace {

// A choice key's default: the name of `value` in the enum's table of names.
template <class E, std::size_t N>
Presence default_choice(const ChoiceTable<E, N>& table, E value) {
  return default_value(std::string(choice_name(table, value)));
}

// An integer key that is an enum's code: its default and range from the enum's values.
template <class E>
double code(E value) {
  return static_cast<double>(value);
}
template <class E>
Presence default_code(E value) {
  return default_value(fmt::format("{}", static_cast<int>(value)));
}

void append_run_control(std::vector<Spec>& t) {
  t.push_back({.name = "InitCondFile", .type = Type::string, .unit = "path", .presence = required(),
               .doc = "Initial-conditions file (GADGET HDF5); the .hdf5 suffix may be omitted."});
  t.push_back({.name = "OutputDir", .type = Type::string, .unit = "path", .presence = required(),
               .doc = "Directory for snapshots and run logs; created if it does not exist."});
  t.push_back({.name = "SnapshotFileBase", .type = Type::string, .unit = "",
               .presence = default_value("snapshot"),
               .doc = "Prefix of the snapshot file names written into OutputDir."});
  t.push_back({.name = "TimeBegin", .type = Type::real, .unit = "internal time",
               .presence = default_value("0"), .min = at_least(0.0),
               .doc = "Simulation time of the initial conditions."});
  t.push_back({.name = "TimeMax", .type = Type::real, .unit = "internal time",
               .presence = required(),
               .doc = "Time at which the run ends with a last snapshot; must be >= TimeBegin."});
  t.push_back({.name = "TimeBetSnapshot", .type = Type::real, .unit = "internal time",
               .presence = default_value("0"), .min = at_least(0.0),
               .doc = "Interval between snapshots; 0: snapshots only at TimeBegin and TimeMax."});
  t.push_back({.name = "MaxSizeTimestep", .type = Type::real, .unit = "internal time",
               .presence = optional("TimeMax - TimeBegin"), .min = above(0.0),
               .doc = "Largest timestep any particle may take, and TreePM's long-range (PM) "
                      "step (docs/gravity.md)."});
  t.push_back({.name = "MinSizeTimestep", .type = Type::real, .unit = "internal time",
               .presence = default_value("0"), .min = at_least(0.0),
               .doc = "The run stops with an error if a particle needs a timestep below this."});
  t.push_back({.name = "CourantFac", .type = Type::real, .unit = "",
               .presence = default_value("0.075"), .min = above(0.0), .max = at_most(1.0),
               .doc = "Courant factor C of the signal-velocity criterion dt = 2 C h / v_sig (h the "
                      "kernel support radius): GADGET-2's CourantFac, SWIFT's CFL_condition."});
}

void append_box_and_units(std::vector<Spec>& t) {
  t.push_back({.name = "BoxSize", .type = Type::real_list, .unit = "internal length",
               .presence = optional("the BoxSize of the IC header"), .min = above(0.0),
               .doc = "Box side length: one value for a cube, or three (L_x L_y L_z)."});
  t.push_back({.name = "PeriodicBoundariesOn", .type = Type::flag, .unit = "",
               .presence = default_value("1"),
               .doc = "1: periodic box; 0: open boundaries (the box then only bounds the tree)."});
  t.push_back({.name = "UnitLength_in_cm", .type = Type::real, .unit = "cm",
               .presence = default_value("3.0856775814913673e21"),
               .min = above(0.0), .doc = "Internal length unit (default 1 kpc)."});
  t.push_back({.name = "UnitMass_in_g", .type = Type::real, .unit = "g",
               .presence = default_value("1.98841586e43"),
               .min = above(0.0), .doc = "Internal mass unit (default 1e10 solar masses)."});
  t.push_back({.name = "UnitVelocity_in_cm_per_s", .type = Type::real, .unit = "cm/s",
               .presence = default_value("1e5"), .min = above(0.0),
               .doc = "Internal velocity unit (default 1 km/s); time unit = length / velocity."});
}

void append_sph(std::vector<Spec>& t) {
  t.push_back({.name = "SphFormulation", .type = Type::choice, .unit = "",
               .presence =
                   default_choice(sph_formulation_choices,
                                  FormulationChoice{SphFormulation::pressure_entropy,
                                                    PressureGradient::lagrangian}),
               .choices = choice_names(sph_formulation_choices),
               .doc = "Equations of motion: Hopkins (2012) eq. 14, 18 or 21, or the "
                      "non-conservative Morris (1996) form."});
  t.push_back({.name = "SmoothingLengthWeight", .type = Type::choice, .unit = "",
               .presence = default_choice(smoothing_length_weight_choices,
                                          SmoothingLengthWeight::number),
               .choices = choice_names(smoothing_length_weight_choices),
               .doc = "xtilde of the h constraint (Hopkins 2012 eq. 3): number = 1, same = x of "
                      "the formulation."});
  t.push_back({.name = "GradHTerms", .type = Type::flag, .unit = "", .presence = default_value("1"),
               .doc = "1: include the grad-h factors f_ij (Hopkins 2012 eq. 12); 0: f_ij = 1."});
  t.push_back({.name = "KernelType", .type = Type::choice, .unit = "",
               .presence = default_value(std::string(kernel_name(KernelType::cubic_spline))),
               .choices = kernel_names(),
               .doc = "SPH kernel, with compact support radius h."});
  t.push_back({.name = "DesNumNgb", .type = Type::real, .unit = "",
               .presence = optional("the kernel's own neighbour number"), .min = above(0.0),
               .doc = "N_ngb in the h constraint (4 pi/3) h^3 ytilde = N_ngb xtilde "
                      "(Hopkins 2012 eq. 3)."});
  t.push_back({.name = "MaxNumNgbDeviation", .type = Type::real, .unit = "",
               .presence = default_value("1e-6"), .min = above(0.0),
               .doc = "Tolerance of the smoothing-length solve on the neighbour-number "
                      "constraint."});
  t.push_back({.name = "GammaAdiabatic", .type = Type::real, .unit = "",
               .presence = default_value("1.6666666666666667"), .min = above(1.0),
               .doc = "Adiabatic index gamma of the ideal-gas equation of state (EquationOfState "
                      "adiabatic; not allowed with isothermal gas)."});
  t.push_back({.name = "EquationOfState", .type = Type::choice, .unit = "",
               .presence = default_choice(equation_of_state_choices, EquationOfState::adiabatic),
               .choices = choice_names(equation_of_state_choices),
               .doc = "adiabatic: ideal gas P = (gamma - 1) rho u, thermal energy evolved; "
                      "isothermal: P = c_s^2 rho, no thermal evolution, viscous heating removed "
                      "(conservation.txt E_out); density-entropy, pressure-entropy or morris96."});
  t.push_back({.name = "IsothermalSoundSpeed", .type = Type::real, .unit = "internal velocity",
               .presence = optional("required with EquationOfState isothermal, else not allowed"),
               .min = above(0.0), .doc = "Sound speed c_s of the isothermal gas."});
}

void append_viscosity(std::vector<Spec>& t) {
  t.push_back({.name = "ArtViscScheme", .type = Type::choice, .unit = "",
               .presence = default_choice(viscosity_scheme_choices,
                                          ViscosityScheme::morris_monaghan),
               .choices = choice_names(viscosity_scheme_choices),
               .doc = "Artificial viscosity: per-particle time-dependent alpha with the source "
                      "max(-div v, 0) (Morris & Monaghan 1997) or the shock indicator d(div v)/dt "
                      "(Cullen & Dehnen 2010), or a constant alpha."});
  t.push_back({.name = "ArtBulkViscConst", .type = Type::real, .unit = "",
               .presence = default_value("1.0"), .min = at_least(0.0),
               .doc = "alpha of the constant scheme; alpha_max of the Morris-Monaghan and "
                      "Cullen-Dehnen schemes."});
  t.push_back({.name = "ArtViscAlphaMin", .type = Type::real, .unit = "",
               .presence = default_value("0.05"), .min = at_least(0.0),
               .doc = "Floor of alpha in the Morris-Monaghan and Cullen-Dehnen schemes (unused "
                      "by the constant scheme)."});
  t.push_back({.name = "ArtViscDecayTime", .type = Type::real, .unit = "h/c",
               .presence = default_value("5.0"), .min = above(0.0),
               .doc = "Decay time of alpha in units of h/c, h the kernel support radius "
                      "(Morris-Monaghan and Cullen-Dehnen schemes)."});
  t.push_back({.name = "BalsaraSwitch", .type = Type::flag, .unit = "",
               .presence = default_value("1"),
               .doc = "1: the Balsara (1989) shear limiter: on each pair's alpha (morris-monaghan, "
                      "constant) or in the shock indicator's source (cullen-dehnen)."});
  t.push_back({.name = "ArtCondScheme", .type = Type::choice, .unit = "",
               .presence = default_choice(conduction_scheme_choices, ConductionScheme::none),
               .choices = choice_names(conduction_scheme_choices),
               .doc = "Artificial thermal conduction: none, or Price (2008) with the signal "
                      "velocity sqrt(abs(P_i - P_j) / rho_ij): it diffuses u wherever "
                      "neighbours' pressures differ (contacts, but also rarefactions and "
                      "shocks; docs/sod.md)."});
  t.push_back({.name = "ArtCondConst", .type = Type::real, .unit = "",
               .presence = default_value("1.0"), .min = at_least(0.0),
               .doc = "alpha_u, the coefficient of the price08 conduction."});
}

void append_output(std::vector<Spec>& t) {
  t.push_back({.name = "OutputAccelerations", .type = Type::flag, .unit = "",
               .presence = default_value("0"),
               .doc = "1: also write the accelerations (hydro, plus gravity and driving when "
                      "on) into snapshots."});
  t.push_back({.name = "SnapshotFormat", .type = Type::choice, .unit = "",
               .presence = default_choice(snapshot_format_choices, SnapshotFormat::gadget),
               .choices = choice_names(snapshot_format_choices),
               .doc = "Snapshot layout: gadget (yt gadget_hdf5, pynbody) or swift (yt swift, "
                      "pynbody, swiftsimio); see docs/snapshot-format.md."});
  t.push_back({.name = "NumFilesPerSnapshot", .type = Type::integer, .unit = "",
               .presence = default_value("1"), .min = at_least(1.0),
               .doc = "Files per snapshot: > 1 splits each into <name>.0.hdf5 ... in ParticleIDs "
                      "order (GADGET multi-file layout; yt and pynbody load the .0 file)."});
  t.push_back({.name = "PowerSpectrumGrid", .type = Type::integer, .unit = "",
               .presence = default_value("0"), .min = at_least(0.0), .max = at_most(4096.0),
               .doc = "N > 0 (even; periodic cubic box): with every snapshot, the velocity "
                      "(volume- and mass-weighted) and density power spectra on an N^3 grid, "
                      "written to OutputDir/spectra/ (docs/snapshot-format.md); 0: none."});
}

void append_restart(std::vector<Spec>& t) {
  t.push_back({.name = "CpuTimeBetRestartFile", .type = Type::real, .unit = "s",
               .presence = default_value("3600"), .min = above(0.0),
               .doc = "Wall-clock seconds between restart sets (OutputDir/restart/), which are "
                      "also written at the end of the run and on SIGTERM, SIGINT or SIGUSR1."});
  t.push_back({.name = "RestartEveryNSteps", .type = Type::integer, .unit = "",
               .presence = default_value("0"), .min = at_least(0.0),
               .doc = "Also write a restart set every this many steps (0: never); for tests "
                      "and debugging, where wall-clock intervals are not reproducible."});
}

void append_timesteps(std::vector<Spec>& t) {
  t.push_back({.name = "IndividualTimesteps", .type = Type::flag, .unit = "",
               .presence = default_value("1"),
               .doc = "1: hierarchical power-of-two time bins per particle; 0: every particle "
                      "takes the smallest step (global step)."});
  t.push_back({.name = "ErrTolIntAccuracy", .type = Type::real, .unit = "",
               .presence = default_value("0.025"), .min = above(0.0),
               .doc = "eta of the acceleration criterion dt = sqrt(2 eta h / a), a the "
                      "acceleration magnitude and h the kernel support radius (with SelfGravity "
                      "1: the Plummer-equivalent softening in place of h, as in GADGET-2)."});
  t.push_back({.name = "TimestepLimiter", .type = Type::flag, .unit = "",
               .presence = default_value("1"),
               .doc = "1: Durier & Dalla Vecchia (2012) limiter: steps within "
                      "TimestepLimiterFactor of every neighbour's, slow neighbours woken; "
                      "neighbours whose own steps are within a factor 2 share the lower bin."});
  t.push_back({.name = "TimestepLimiterFactor", .type = Type::real, .unit = "",
               .presence = default_value("4"), .min = at_least(2.0),
               .doc = "Largest ratio of a particle's step to a neighbour's (rounded down to a "
                      "power of two)."});
}

void append_injection(std::vector<Spec>& t) {
  t.push_back({.name = "InjectionEnergy", .type = Type::real, .unit = "internal energy",
               .presence = default_value("0"), .min = at_least(0.0),
               .doc = "Energy added at TimeBegin to the InjectionParticles particles nearest "
                      "InjectionCentre (0: none)."});
  t.push_back({.name = "InjectionCentre", .type = Type::real_list, .unit = "internal length",
               .presence = optional("the box centre"),
               .doc = "Point around which the energy is injected: x y z (one value: all three)."});
  t.push_back({.name = "InjectionParticles", .type = Type::integer, .unit = "",
               .presence = default_value("64"), .min = at_least(1.0),
               .doc = "Number of particles nearest InjectionCentre that share InjectionEnergy."});
  t.push_back({.name = "InjectionShape", .type = Type::choice, .unit = "",
               .presence = default_choice(injection_shape_choices, InjectionShape::tophat),
               .choices = choice_names(injection_shape_choices),
               .doc = "Shares of the energy: equal (tophat) or by the kernel weight W(r, H), H "
                      "the distance of the first particle beyond them (kernel)."});
}

void append_domain(std::vector<Spec>& t) {
  t.push_back({.name = "DomainImbalanceLimit", .type = Type::real, .unit = "",
               .presence = default_value("1.1"), .min = at_least(1.0),
               .doc = "With MPI: the particles are redistributed over the ranks when the "
                      "largest rank's work exceeds this multiple of the mean (checked every "
                      "step)."});
  t.push_back({.name = "DomainHaloMargin", .type = Type::real, .unit = "",
               .presence = default_value("1.1"), .min = at_least(1.05),
               .doc = "With MPI: ghosts are imported out to this multiple of max(h_i, h_j); "
                      "widened automatically when h grows more within a step."});
  t.push_back({.name = "DomainHaloSkin", .type = Type::real, .unit = "",
               .presence = default_value("0.1"), .min = at_least(0.0),
               .doc = "With MPI: ghosts are imported 2 skin farther, skin = this times the "
                      "largest h; the ghosts are then drifted with their owners' state and the "
                      "halo rebuilt only once some particle has moved more than the skin."});
}

void append_turbulence_driving(std::vector<Spec>& t) {
  t.push_back({.name = "TurbDriveAcceleration", .type = Type::real,
               .unit = "internal length / time^2", .presence = default_value("0"),
               .min = at_least(0.0),
               .doc = "rms over the box of the stochastic driving acceleration (Ornstein-Uhlenbeck "
                      "modes, docs/turbulence.md; periodic box); 0: no driving."});
  t.push_back({.name = "TurbDriveKMin", .type = Type::real, .unit = "2 pi / L",
               .presence = default_value("1"), .min = above(0.0),
               .doc = "Smallest driven wavenumber, in units of 2 pi / L (inclusive)."});
  t.push_back({.name = "TurbDriveKMax", .type = Type::real, .unit = "2 pi / L",
               .presence = default_value("3"), .min = above(0.0), .max = at_most(32.0),
               .doc = "Largest driven wavenumber, in units of 2 pi / L (inclusive); at least TurbDriveKMin."});
  t.push_back({.name = "TurbDriveSolenoidalWeight", .type = Type::real, .unit = "",
               .presence = default_value("1"), .min = at_least(0.0), .max = at_most(1.0),
               .doc = "zeta of the projection zeta P_perp + (1 - zeta) P_par (Federrath et al. "
                      "2010): 1 purely solenoidal, 0 purely compressive driving."});
  t.push_back({.name = "TurbDriveCorrelationTime", .type = Type::real, .unit = "internal time",
               .presence = default_value("1"), .min = above(0.0),
               .doc = "Autocorrelation time T of the Ornstein-Uhlenbeck mode amplitudes."});
  t.push_back({.name = "TurbDriveUpdateTime", .type = Type::real, .unit = "internal time",
               .presence = optional("TurbDriveCorrelationTime / 20"), .min = above(0.0),
               .doc = "The driving field is updated (exact OU step) every this much time from "
                      "TimeBegin and constant in between."});
  t.push_back({.name = "TurbDriveSeed", .type = Type::integer, .unit = "",
               .presence = default_value("42"), .min = at_least(0.0),
               .doc = "Seed of GSL's MT19937 generator for the driving (the same on every rank)."});
}

void append_gravity(std::vector<Spec>& t) {
  t.push_back({.name = "SelfGravity", .type = Type::flag, .unit = "",
               .presence = default_value("0"),
               .doc = "1: self-gravity of the gas and the collisionless particles "
                      "(docs/gravity.md): by the tree in an open box, by TreePM (PMGridSize) in "
                      "a periodic cube; gas and collisionless particles on any number of MPI "
                      "ranks. ICs with collisionless particles need it."});
  t.push_back({.name = "GravityConstantInternal", .type = Type::real,
               .unit = "internal length^3 / (mass time^2)", .presence = default_value("0"),
               .min = at_least(0.0),
               .doc = "G in internal units; 0: from the unit system, G_cgs UnitMass_in_g / "
                      "(UnitLength_in_cm UnitVelocity_in_cm_per_s^2) (as GADGET)."});
  t.push_back({.name = "TypeOfOpeningCriterion", .type = Type::integer, .unit = "",
               .presence = default_code(gravity::OpeningCriterion::relative),
               .min = at_least(code(gravity::OpeningCriterion::geometric)),
               .max = at_most(code(gravity::OpeningCriterion::relative)),
               .doc = "Tree opening: 0 geometric (Barnes & Hut, ErrTolTheta), 1 GADGET-2's "
                      "relative criterion (ErrTolForceAcc; ErrTolTheta for the first force)."});
  t.push_back({.name = "ErrTolTheta", .type = Type::real, .unit = "",
               .presence = default_value("0.5"), .min = above(0.0), .max = at_most(1.0),
               .doc = "Opening angle theta of the geometric criterion l / r > theta."});
  t.push_back({.name = "ErrTolForceAcc", .type = Type::real, .unit = "",
               .presence = default_value("0.005"), .min = above(0.0), .max = at_most(1.0),
               .doc = "alpha of the relative criterion G M l^2 / r^4 > alpha a_old, a_old the "
                      "particle's last gravitational acceleration (Springel 2005, eq. 18)."});
  const std::array<const char*, gravity::num_particle_types> particles{
      "the gas (PartType0)",          "halo particles (PartType1)",
      "disk particles (PartType2)",   "bulge particles (PartType3)",
      "star particles (PartType4)",   "boundary particles (PartType5)"};
  for (int k = 0; k < gravity::num_particle_types; ++k)
    t.push_back({.name = gravity::softening_keys[k], .type = Type::real, .unit = "internal length",
                 .presence = optional("required with SelfGravity 1 if the ICs hold the type"),
                 .min = above(0.0),
                 .doc = std::string("Plummer-equivalent gravitational softening eps of ") +
                        particles[k] +
                        " (spline support 2.8 eps; Springel 2005, sec. 2.1)."});
  t.push_back({.name = "PMGridSize", .type = Type::integer, .unit = "",
               .presence = optional("required with SelfGravity 1 in a periodic box"),
               .min = at_least(4.0), .max = at_most(4096.0),
               .doc = "Nodes per side of TreePM's particle-mesh (GADGET-2's PMGRID): the "
                      "long-range force by FFT, TSC assignment (Springel 2005, sec. 3.2)."});
  t.push_back({.name = "TreePMSplitScale", .type = Type::real, .unit = "mesh cells",
               .presence = default_value("1.25"), .min = above(0.0),
               .doc = "r_s of TreePM's Gaussian force split in mesh cells (GADGET-2's ASMTH): "
                      "the mesh keeps exp(-k^2 r_s^2) of each mode, the tree erfc(r / 2 r_s)."});
  t.push_back({.name = "TreePMCutoff", .type = Type::real, .unit = "split scales",
               .presence = default_value("4.5"), .min = above(0.0),
               .doc = "The short-range tree walk stops at r_cut = this times r_s (GADGET-2's "
                      "RCUT); r_cut must be at most half the box."});
  t.push_back({.name = "MaxRMSDisplacementFac", .type = Type::real, .unit = "split scales",
               .presence = default_value("0.2"), .min = above(0.0),
               .doc = "TreePM's long-range (PM) step: the mass-weighted rms velocity about the "
                      "mean times the step is at most this times r_s (GADGET-2's "
                      "MaxRMSDisplacementFac; docs/gravity.md, \"Time integration\")."});
}

std::vector<Spec> build_registry() {
  std::vector<Spec> table;
  append_run_control(table);
  append_box_and_units(table);
  append_sph(table);
  append_viscosity(table);
  append_output(table);
  append_restart(table);
  append_timesteps(table);
  append_injection(table);
  append_turbulence_driving(table);
  append_gravity(table);
  append_domain(table);
  return table;
}

}  // namespace

const std::vector<Spec>& registry() {
  static const std::vector<Spec> table = build_registry();
  return table;
}

}  // namespace psph::params
