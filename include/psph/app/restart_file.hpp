#pragma once
// One file of a restart set (restart_set.hpp): what one rank saves of a run, in HDF5.
//   /Header     FormatVersion, CodeVersion, NumRanks, Rank, TotalParticles, ParticlesInFile,
//               TotalMass, PhysicsKeys, PhysicsKeysChecksum, OptionalFields (attributes; the
//               last the optional fields both particle sets hold, core/optional_fields.hpp)
//   /Run        Time, Step, SnapshotNumber, NextSnapshotTime, ParticleUpdates, SegmentBegin,
//               SegmentEnd, TimelineTick, BoxSize, PeriodicBox, StartParticleCount,
//               StartTotalMass, EnergyIn, EnergyOut, PMStepBegin, PMStepEnd (attributes; the
//               TreePM step's ticks, both TimelineTick between steps); DrivingState (uint64 words of the
//               turbulence driving's state, DrivingStateBytes long; only with driving)
//   /Particles  one rank-1 dataset per field the particles hold (Particles::field_names: "id",
//               "pos.x", ...; of the optional fields those OptionalFields names): the
//               particles the rank owns, in their array order (float64; id uint64)
//   /Steps      TimeBin, StepBegin, StepEnd of the same particles (uint64)
//   /Ghosts, /GhostSteps  the same for the rank's ghosts (copies of other ranks' particles), in
//               their array order behind the owned particles
//   /Domain     GhostsInFile, HaloMargin, HaloBuilt, HaloCoverage, HaloSkin (attributes);
//               HAtBuild, PosAtBuild.{x,y,z} (a row per owned particle), SendCounts, RecvCounts
//               (a row per rank), SendLists (the owned indices sent to rank 0, then 1, ...):
//               the bookkeeping of domain_state.hpp, empty on one rank
//   /Tree       PosAtBuild.{x,y,z}: the positions the octree was last built from, a row per
//               particle (owned, then ghosts) in their array order, or no rows: the refitted
//               tree (Octree::refit) is that build's, so a continued run rebuilds it from them
//   /Collisionless, /CollisionlessSteps  the same as /Particles and /Steps for the collisionless
//               particles (Collisionless::field_names; one rank: all of them), in array order
// A run on the set's rank count continues from /Particles, /Ghosts and /Domain of its own file
// exactly; on another rank count the /Particles of all files are decomposed anew. Every value
// is stored in its own width, so reading gives it back bit for bit.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "psph/app/particle_totals.hpp"
#include "psph/core/box.hpp"
#include "psph/core/collisionless.hpp"
#include "psph/core/optional_fields.hpp"
#include "psph/core/particles.hpp"
#include "psph/domain/domain_state.hpp"
#include "psph/io/hdf5_handle.hpp"
#include "psph/timestep/particle_steps.hpp"
#include "psph/timestep/timeline.hpp"

namespace psph {

// Bumped whenever the layout or the meaning of any saved value changes; a set of another
// version is refused.
// 2: ghosts and domain state; 3: driving, /Tree; 4: EnergyOut, the heat_removed field;
// 5: /Collisionless; 6: acc_pm, potential_pm (fields of both), PMStepBegin, PMStepEnd;
// 7: OptionalFields, and only the fields it names of the optional ones; 8: dthermal_dt of
// pressure-entropy is the rate of A^(1/gamma) (EvolvedField::kick_exponent), the y_rate field;
// 9: the own_dt field
inline constexpr int restart_format_version = 9;

struct RestartHeader {
  int format_version = restart_format_version;
  std::string code_version;  // PSPH_VERSION of the writer (information only)
  int num_ranks = 1;         // files in the set
  int rank = 0;              // this file's index
  std::uint64_t total_particles = 0;  // of the whole set
  std::uint64_t particles_in_file = 0;
  double total_mass = 0.0;            // of the whole set (particle_totals)
  std::string physics_keys;           // physics_keys_text() of the run's parameter file
  std::string physics_checksum;       // keys_checksum(physics_keys)
  OptionalFields fields;              // the optional fields the particles hold
};

// The run's scalars: the clock and counters of Simulation and the stepper's segment.
struct RestartRun {
  double time = 0.0;
  long step = 0;
  int snapshot_number = 0;  // number of the next snapshot
  double next_snapshot_time = 0.0;
  long long particle_updates = 0;
  double segment_begin = 0.0, segment_end = 0.0;  // the stepper's Timeline
  Tick now = 0;                                   // its current tick
  Tick pm_begin = 0, pm_end = 0;  // TreePM's current long-range step (long_range_stepper.hpp)
  Box box;
  ParticleTotals start;  // at the start of the run, what check_particle_totals compares with
  double energy_in = 0.0;           // the driving work so far (conservation E_in)
  double energy_out = 0.0;          // the heat an isothermal gas removed so far (E_out)
  std::vector<std::byte> driving;   // TurbulenceDriving::state(); empty without driving
};

// Writes header, run, the particles [begin, end) of p and steps, the ghosts
// [end, end + domain.halo.ghosts), the domain state and the tree's build positions (rows
// [begin, end + ghosts) of tree_build, or none if it is empty) and the collisionless particles c
// with their steps to path, then syncs the file to disk. Throws
// psph::RunError("<file>: <object>: <problem>"); std::logic_error if p (or c, unless empty)
// holds other optional fields than header.fields.
void write_restart_file(const std::filesystem::path& path, const RestartHeader& header,
                        const RestartRun& run, const Particles& p, const ParticleSteps& steps,
                        std::size_t begin, std::size_t end, const DomainState& domain = {},
                        const Vec3Field& tree_build = {}, const Collisionless& c = {},
                        const ParticleSteps& c_steps = {});

// An open restart file whose header and run were read and checked; the particles are read on
// demand. Every problem throws psph::InputError("<file>: <object>: <problem>"): not HDF5 or
// truncated, another FormatVersion, a missing or mistyped attribute or dataset, a dataset
// without ParticlesInFile rows, a step outside the timeline. The particle sets read into are
// made to hold the file's OptionalFields (hold_optional_fields).
class RestartFileReader {
 public:
  explicit RestartFileReader(const std::filesystem::path& path);

  const RestartHeader& header() const { return header_; }
  const RestartRun& run() const { return run_; }
  // Appends the file's collisionless particles and their steps to c and steps; also InputError
  // for a type outside 1-5.
  void append_collisionless(Collisionless& c, ParticleSteps& steps) const;
  // Reads the particles and steps of the file into [offset, offset + particles_in_file) of p
  // and steps, which must be that large.
  void read_into(Particles& p, ParticleSteps& steps, std::size_t offset) const;
  // The writing rank's whole local state: p and steps become its owned particles and ghosts,
  // and the domain state is returned; also InputError for a /Domain that does not fit the
  // header (lists of another rank count, indices beyond the owned particles, ...).
  DomainState read_local(Particles& p, ParticleSteps& steps) const;
  // /Tree of the writing rank: `rows` positions per axis (its owned particles and ghosts), or
  // empty if none were saved; InputError for any other row count.
  Vec3Field read_tree_build(std::size_t rows) const;

 private:
  std::string file_;
  h5::File handle_;
  RestartHeader header_;
  RestartRun run_;
};

}  // namespace psph
