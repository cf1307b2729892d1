// Domain: Peano-Hilbert decomposition and rebalancing (decomposition.hpp, exchange.hpp) of the gas
// and the collisionless particles together.
#include <algorithm>
#include <limits>
#include <numeric>

#include "psph/domain/decomposition.hpp"
#include "psph/domain/domain.hpp"

namespace psph {
namespace {

// The key grid's corner and extent: a cube from the box's corner (periodic) or the global
// bounding box's, as wide as their widest side. A grid scaled to each side instead would make
// the curve's cells as long as the box in its long direction: the segments of a tube (the Sod
// box, 2 x 0.5 x 0.5) would be cut across its short sides, and every rank's halo would be a
// large part of it (measured: halo fraction 0.63 on 2 ranks).
void cubic(std::array<double, 3>& extent) {
  const double side = std::max({extent[0], extent[1], extent[2]});
  extent = {side, side, side};
}

// -min, max per axis of the positions pos (n of them) folded into e.
void widen_bounds(const Vec3Field& pos, std::size_t n, std::array<double, 6>& e) {
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      e[a] = std::max(e[a], -pos[a][i]), e[3 + a] = std::max(e[3 + a], pos[a][i]);
}

void key_frame(const Ranks& ranks, const Particles& p, const Collisionless& c, const Box& box,
               std::array<double, 3>& lo, std::array<double, 3>& extent) {
  if (box.periodic) {
    lo = {0.0, 0.0, 0.0}, extent = box.size;
    cubic(extent);
    return;
  }
  std::array<double, 6> e;  // -min, max per axis
  e.fill(-std::numeric_limits<double>::infinity());
  widen_bounds(p.pos, p.size(), e);
  widen_bounds(c.pos, c.size(), e);
  ranks.max_each(e);
  for (int a = 0; a < 3; ++a) {
    lo[a] = -e[a];
    const double span = e[3 + a] - lo[a];
    extent[a] = span > 0.0 ? span * (1.0 + 1e-12) : 1.0;
  }
  cubic(extent);
}

double local_cost(std::span<const double> cost) {
  return std::accumulate(cost.begin(), cost.end(), 0.0);
}

// One particle set's keys, sorted (stable), with the order that sorts them and their costs
// (empty cost: 1 each).
struct SortedKeys {
  std::vector<std::uint32_t> order;
  std::vector<PHKey> keys;
  std::vector<double> cost;
};

SortedKeys sorted_keys(const Vec3Field& pos, std::size_t n, std::span<const double> cost,
                       const std::array<double, 3>& lo, const std::array<double, 3>& extent) {
  const std::vector<PHKey> keys = peano_hilbert_keys(pos, n, lo, extent);
  SortedKeys s{std::vector<std::uint32_t>(n), std::vector<PHKey>(n), std::vector<double>(n, 1.0)};
  std::iota(s.order.begin(), s.order.end(), 0u);
  std::stable_sort(s.order.begin(), s.order.end(),
                   [&](auto a, auto b) { return keys[a] < keys[b]; });
  for (std::size_t k = 0; k < n; ++k) {
    s.keys[k] = keys[s.order[k]];
    if (!cost.empty()) s.cost[k] = cost[s.order[k]];
  }
  return s;
}

// The splitters of the keys of both sets together (merged in key order, gas first among equal
// keys), the segments of equal summed cost.
std::vector<PHKey> joint_splitters(const Ranks& ranks, const SortedKeys& gas,
                                   const SortedKeys& others, int samples_per_rank) {
  if (others.keys.empty())
    return equal_cost_splitters(ranks, gas.keys, gas.cost, samples_per_rank);
  const std::size_t n = gas.keys.size() + others.keys.size();
  std::vector<PHKey> keys(n);
  std::vector<double> cost(n);
  for (std::size_t i = 0, j = 0, k = 0; k < n; ++k) {
    const bool from_gas = j == others.keys.size() ||
                          (i < gas.keys.size() && gas.keys[i] <= others.keys[j]);
    keys[k] = from_gas ? gas.keys[i] : others.keys[j];
    cost[k] = from_gas ? gas.cost[i++] : others.cost[j++];
  }
  return equal_cost_splitters(ranks, keys, cost, samples_per_rank);
}

// The set put into key order (with its steps) and sent to the owners of its keys.
template <class P>
ExchangeVolume move_to_owners(const Ranks& ranks, P& p, ParticleSteps& steps, const SortedKeys& s,
                              std::span<const PHKey> splitters,
                              const std::optional<ExchangeFault>& fault) {
  p.permute(s.order);
  steps.permute(s.order);
  std::vector<int> dest(s.keys.size());
  for (std::size_t k = 0; k < s.keys.size(); ++k) dest[k] = owner_of(s.keys[k], splitters);
  return exchange_particles(ranks, p, steps, dest, fault);
}

template <class P>
void keep_slice_of(P& p, ParticleSteps& steps, int rank, int size) {
  const std::size_t n = p.size();
  const std::size_t begin = n * rank / size, end = n * (rank + 1) / size;
  std::vector<std::uint32_t> slice(end - begin);
  std::iota(slice.begin(), slice.end(), static_cast<std::uint32_t>(begin));
  p.permute(slice);
  steps.permute(slice);
}

}  // namespace

void Domain::decompose(Particles& p, ParticleSteps& steps, const Box& box,
                       std::span<const double> cost, const CollisionlessShare& c) {
  if (size_ == 1) return;
  drop_ghosts(p, steps);
  const Collisionless none;
  const Collisionless& others = c.particles ? *c.particles : none;
  std::array<double, 3> lo, extent;
  key_frame(ranks_, p, others, box, lo, extent);
  const SortedKeys gas = sorted_keys(p.pos, p.size(), cost, lo, extent);
  const SortedKeys more = sorted_keys(others.pos, others.size(), c.cost, lo, extent);
  const std::vector<PHKey> splitters =
      joint_splitters(ranks_, gas, more, options_.samples_per_rank);
  const ExchangeVolume v = move_to_owners(ranks_, p, steps, gas, splitters, fault_);
  halo_ = Halo{};
  owned_ = p.size();
  ++counters_.exchanges;
  counters_.exchanged_particles += v.particles;
  counters_.exchange_bytes += v.bytes;
  if (!c.particles) return;
  const ExchangeVolume w = move_to_owners(ranks_, *c.particles, *c.steps, more, splitters, fault_);
  counters_.exchanged_collisionless += w.particles;
  counters_.collisionless_exchange_bytes += w.bytes;
}

double Domain::imbalance(std::span<const double> cost, std::span<const double> c_cost) const {
  const double mine = local_cost(cost) + local_cost(c_cost);
  const double total = sum(mine), worst = max(mine);
  return total > 0.0 ? worst * size_ / total : 1.0;
}

bool Domain::rebalance(Particles& p, ParticleSteps& steps, const Box& box,
                       std::span<const double> cost, const CollisionlessShare& c) {
  if (size_ == 1 || imbalance(cost, c.cost) <= options_.imbalance_limit) return false;
  decompose(p, steps, box, cost, c);
  return true;
}

void Domain::keep_slice(Particles& p, ParticleSteps& steps) const {
  keep_slice_of(p, steps, rank_, size_);
}

void Domain::keep_slice(Collisionless& c, ParticleSteps& steps) const {
  keep_slice_of(c, steps, rank_, size_);
}

}  // namespace psph
