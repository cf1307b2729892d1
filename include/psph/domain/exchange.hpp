#pragma once
// Moving whole particles between ranks (MPI_Alltoallv of particle records: the gas, Particles, or
// the collisionless particles, Collisionless, each with its step state), with the check that
// nothing was lost, duplicated or altered: every rank declares to each destination the count and
// a mass checksum of the block it sends, the receiver verifies the block, and the global count and
// checksum after the exchange must equal those before. The checksum is the sum modulo 2^64 of the
// masses' bit patterns: exact and independent of the order, unlike a floating-point mass total.
#include <cstdint>
#include <optional>
#include <span>

#include "psph/core/collisionless.hpp"
#include "psph/core/particles.hpp"
#include "psph/ranks/ranks.hpp"
#include "psph/timestep/particle_steps.hpp"

namespace psph {

// A fault injected on purpose (tests only): the receiving rank `to` drops the last record of the
// block from `from`, or doubles the mass of its first record, before the checks.
struct ExchangeFault {
  enum class Kind { drop_record, alter_mass };
  int from = 0, to = 0;
  Kind kind = Kind::drop_record;
};

struct ExchangeVolume {
  std::uint64_t particles = 0;  // records sent to other ranks
  std::uint64_t bytes = 0;
};

// Sends particle i (of p.size(), with its step state) to rank dest[i]. On return p and steps
// hold this rank's particles: the blocks of ranks 0, 1, ... in turn, each in its sender's order.
// Collective. Throws RunError on every rank, naming the sending and receiving ranks, if a block
// or the global count or mass differs from what was sent. P: Particles or Collisionless.
template <class P>
ExchangeVolume exchange_particles(const Ranks& ranks, P& p, ParticleSteps& steps,
                                  std::span<const int> dest,
                                  const std::optional<ExchangeFault>& fault = {});

// The exchange checksum of the masses of particles [first, first + count).
std::uint64_t mass_checksum(std::span<const double> mass);

}  // namespace psph
