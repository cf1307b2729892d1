#include "psph/domain/exchange.hpp"

#include <fmt/format.h>

#include <bit>
#include <cstring>
#include <numeric>
#include <string>
#include <vector>

#include "psph/core/error.hpp"
#include "psph/domain/particle_record.hpp"

namespace psph {
namespace {

// What a rank declares it sends to one destination, and what a receiver found in a block.
struct Block {
  std::uint64_t count = 0, checksum = 0;
};

// The first mismatching block a rank received (from = -1: none), for the error message.
struct Mismatch {
  int from = -1;
  Block declared, received;
};

// Indices of the particles grouped by destination (stable) and the count for each destination.
std::vector<std::uint32_t> order_by_destination(std::span<const int> dest, int ranks,
                                                std::vector<int>& counts) {
  counts.assign(ranks, 0);
  for (const int d : dest) ++counts[d];
  std::vector<int> start(ranks, 0);
  std::exclusive_scan(counts.begin(), counts.end(), start.begin(), 0);
  std::vector<std::uint32_t> order(dest.size());
  for (std::size_t i = 0; i < dest.size(); ++i)
    order[start[dest[i]]++] = static_cast<std::uint32_t>(i);
  return order;
}

// What the error message calls the particles of each structure.
const char* kind(const Particles&) { return "particle"; }
const char* kind(const Collisionless&) { return "collisionless particle"; }

template <class P>
std::vector<Block> declared_blocks(const P& p, std::span<const std::uint32_t> order,
                                   std::span<const int> counts) {
  std::vector<Block> blocks(counts.size());
  std::size_t k = 0;
  for (std::size_t r = 0; r < counts.size(); ++r)
    for (int n = 0; n < counts[r]; ++n, ++k) {
      ++blocks[r].count;
      blocks[r].checksum += std::bit_cast<std::uint64_t>(p.mass[order[k]]);
    }
  return blocks;
}

void apply_fault(const ExchangeFault& fault, int rank, std::size_t mass_offset,
                 std::size_t stride, std::vector<int>& recv_counts, std::vector<int>& displs,
                 std::vector<std::byte>& buffer) {
  if (fault.to != rank || recv_counts[fault.from] == 0) return;
  if (fault.kind == ExchangeFault::Kind::drop_record) {
    --recv_counts[fault.from];  // the record stays in the buffer, unread: lost
    return;
  }
  std::byte* mass = buffer.data() + displs[fault.from] * stride + mass_offset;
  double m;
  std::memcpy(&m, mass, sizeof m);
  m *= 2.0;
  std::memcpy(mass, &m, sizeof m);
}

struct Totals {
  std::uint64_t count = 0, checksum = 0;
};

template <class P>
Totals global_totals(const Ranks& ranks, const P& p) {
  std::uint64_t t[2] = {p.size(), mass_checksum(p.mass)};
  ranks.sum_each(t);
  return {t[0], t[1]};
}

// Every rank's first mismatching block, known to all ranks; throws the same RunError on every
// rank if there is any, or if the global totals changed.
void check_exchange(const Ranks& ranks, const char* what, const Totals& before,
                    const Totals& after, Mismatch local) {
  const std::vector<Mismatch> all = ranks.all_gather(local);
  std::string blocks;
  for (int r = 0; r < ranks.size(); ++r)
    if (all[r].from >= 0)
      blocks += fmt::format("; rank {} sent rank {} {} particles (mass checksum {:#x}), rank {} "
                            "received {} (mass checksum {:#x})",
                            all[r].from, r, all[r].declared.count, all[r].declared.checksum, r,
                            all[r].received.count, all[r].received.checksum);
  if (blocks.empty() && before.count == after.count && before.checksum == after.checksum) return;
  throw RunError(fmt::format("{} exchange lost or altered particles: {} particles before, {} "
                             "after, mass checksum {:#x} before, {:#x} after{}",
                             what, before.count, after.count, before.checksum, after.checksum,
                             blocks));
}

template <class P>
Mismatch first_mismatch(const P& p, std::span<const Block> declared,
                        std::span<const int> counts) {
  std::size_t first = 0;
  for (std::size_t r = 0; r < declared.size(); ++r) {
    const std::span<const double> mass(p.mass.data() + first, counts[r]);
    const Block got{static_cast<std::uint64_t>(counts[r]), mass_checksum(mass)};
    first += counts[r];
    if (got.count != declared[r].count || got.checksum != declared[r].checksum)
      return {static_cast<int>(r), declared[r], got};
  }
  return {};
}

}  // namespace

std::uint64_t mass_checksum(std::span<const double> mass) {
  std::uint64_t sum = 0;
  for (const double m : mass) sum += std::bit_cast<std::uint64_t>(m);
  return sum;
}

template <class P>
ExchangeVolume exchange_particles(const Ranks& ranks, P& p, ParticleSteps& steps,
                                  std::span<const int> dest,
                                  const std::optional<ExchangeFault>& fault) {
  const int rank = ranks.rank();
  const Totals before = global_totals(ranks, p);
  std::vector<int> send_counts, recv_counts(ranks.size());
  const std::vector<std::uint32_t> order = order_by_destination(dest, ranks.size(), send_counts);
  const std::vector<Block> sent = declared_blocks(p, order, send_counts);
  const std::vector<Block> declared = ranks.all_to_all_each(std::span<const Block>(sent));
  for (int r = 0; r < ranks.size(); ++r) recv_counts[r] = static_cast<int>(declared[r].count);
  std::vector<int> recv_displs(ranks.size(), 0);
  std::exclusive_scan(recv_counts.begin(), recv_counts.end(), recv_displs.begin(), 0);
  const std::size_t stride = record_size(p, steps);
  std::vector<std::byte> out(order.size() * stride);
  pack_records(p, steps, order, out.data());
  std::vector<std::byte> in = ranks.all_to_all_bytes(out, stride, send_counts, recv_counts);
  if (fault)
    apply_fault(*fault, rank, record_mass_offset(p, steps), stride, recv_counts, recv_displs, in);
  const int kept = std::accumulate(recv_counts.begin(), recv_counts.end(), 0);
  p.resize(kept);
  steps.resize(kept);
  for (int r = 0, first = 0; r < ranks.size(); first += recv_counts[r], ++r)
    unpack_records(p, steps, first, recv_counts[r], in.data() + recv_displs[r] * stride);
  check_exchange(ranks, kind(p), before, global_totals(ranks, p),
                 first_mismatch(p, declared, recv_counts));
  const std::uint64_t moved = order.size() - static_cast<std::uint64_t>(send_counts[rank]);
  return {moved, moved * stride};
}

template ExchangeVolume exchange_particles(const Ranks&, Particles&, ParticleSteps&,
                                           std::span<const int>,
                                           const std::optional<ExchangeFault>&);
template ExchangeVolume exchange_particles(const Ranks&, Collisionless&, ParticleSteps&,
                                           std::span<const int>,
                                           const std::optional<ExchangeFault>&);

}  // namespace psph
