#pragma once
// A particle as one record of bytes for MPI transfer: every field of its structure's
// for_each_field (P: Particles for the gas, Collisionless for types 1-5) and the step state (bin,
// begin, end), in that order, so that a field added to either structure travels without a change
// here.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

#include "psph/timestep/particle_steps.hpp"

namespace psph {

template <class P, class F>
void for_each_record_field(P& p, ParticleSteps& steps, F&& f) {
  p.for_each_field(f);
  f(steps.bin);
  f(steps.begin);
  f(steps.end);
}

// Bytes of one record.
template <class P>
std::size_t record_size(P& p, ParticleSteps& steps) {
  std::size_t bytes = 0;
  for_each_record_field(p, steps, [&](auto& field) { bytes += sizeof(field[0]); });
  return bytes;
}

// Writes the records of particles which[0..] one after another to out.
template <class P>
void pack_records(P& p, ParticleSteps& steps, std::span<const std::uint32_t> which,
                  std::byte* out) {
  const std::size_t stride = record_size(p, steps);
  std::size_t offset = 0;
  for_each_record_field(p, steps, [&](auto& field) {
    constexpr std::size_t size = sizeof(field[0]);
    for (std::size_t k = 0; k < which.size(); ++k)
      std::memcpy(out + k * stride + offset, &field[which[k]], size);
    offset += size;
  });
}

// Stores count records from in at indices [first, first + count) (p and steps already sized).
template <class P>
void unpack_records(P& p, ParticleSteps& steps, std::size_t first, std::size_t count,
                    const std::byte* in) {
  const std::size_t stride = record_size(p, steps);
  std::size_t offset = 0;
  for_each_record_field(p, steps, [&](auto& field) {
    constexpr std::size_t size = sizeof(field[0]);
    for (std::size_t k = 0; k < count; ++k)
      std::memcpy(&field[first + k], in + k * stride + offset, size);
    offset += size;
  });
}

// Byte offset of the mass within a record (for the exchange checks and their test hook).
template <class P>
std::size_t record_mass_offset(P& p, ParticleSteps& steps) {
  std::size_t offset = 0, mass = 0;
  for_each_record_field(p, steps, [&](auto& field) {
    if (static_cast<const void*>(&field) == static_cast<const void*>(&p.mass)) mass = offset;
    offset += sizeof(field[0]);
  });
  return mass;
}

}  // namespace psph
