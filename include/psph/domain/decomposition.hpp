#pragma once
// Splitting the global Peano-Hilbert key order into one contiguous segment per rank of equal
// cost, never by gathering every key: each rank walks its own sorted keys and emits a sample
// whenever 1/samples_per_rank of its cost has accumulated, weighted by that cost; the samples of
// all ranks are gathered and sorted, and first splitters put where their running cost crosses
// multiples of total / ranks (each off by at most one sample's weight per rank). Each is then
// refined by bisection in key space to the smallest key below which the global cost (one
// allreduce of every rank's prefix sums per round, all splitters at once, at most 63 rounds)
// reaches its target: segments of equal cost to within one particle's cost.
#include <span>
#include <vector>

#include "psph/domain/peano_hilbert.hpp"
#include "psph/ranks/ranks.hpp"

namespace psph {

// splitters[r - 1] is the first key of rank r (r = 1..ranks-1); keys below splitters[0] belong to
// rank 0. keys are this rank's keys in increasing order, cost[k] the cost of keys[k]. Collective.
std::vector<PHKey> equal_cost_splitters(const Ranks& ranks, std::span<const PHKey> keys,
                                        std::span<const double> cost, int samples_per_rank);

// The rank whose segment holds key.
int owner_of(PHKey key, std::span<const PHKey> splitters);

}  // namespace psph
