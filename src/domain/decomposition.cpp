#include "psph/domain/decomposition.hpp"

#include <algorithm>
#include <numeric>

namespace psph {
namespace {

struct Sample {
  PHKey key;     // the last key of the stretch the sample stands for
  double cost;   // the cost of that stretch
};

std::vector<Sample> local_samples(std::span<const PHKey> keys, std::span<const double> cost,
                                  int samples_per_rank) {
  const double total = std::accumulate(cost.begin(), cost.end(), 0.0);
  const double quantum = total / samples_per_rank;
  std::vector<Sample> samples;
  double pending = 0.0;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    pending += cost[k];
    const bool last = k + 1 == keys.size();
    if ((pending >= quantum || last) && (k + 1 == keys.size() || keys[k + 1] != keys[k])) {
      samples.push_back({keys[k], pending});
      pending = 0.0;
    }
  }
  return samples;
}

std::vector<Sample> gather_samples(const Ranks& ranks, const std::vector<Sample>& mine) {
  std::vector<Sample> all = ranks.all_gather(std::span<const Sample>(mine));
  std::sort(all.begin(), all.end(), [](const Sample& a, const Sample& b) { return a.key < b.key; });
  return all;
}

// First guesses from the samples: where the running sample cost crosses k / ranks of the total.
std::vector<PHKey> sampled_splitters(const std::vector<Sample>& all, int ranks) {
  double total = 0.0;
  for (const Sample& s : all) total += s.cost;
  std::vector<PHKey> splitters(ranks - 1, all.empty() ? 0 : all.back().key + 1);
  double below = 0.0;  // cost of the samples before index k
  std::size_t k = 0;
  for (int r = 1; r < ranks; ++r) {
    const double target = total * r / ranks;
    // Advance while including the next sample brings the running cost closer to the target.
    while (k < all.size() && below + all[k].cost - target < target - below) below += all[k++].cost;
    splitters[r - 1] = k == 0 ? 0 : all[k - 1].key + 1;
  }
  return splitters;
}

// The global cost of the keys below each of `at` (one allreduce, then the root's result
// broadcast, so that it is the same bits on every rank).
class CostBelow {
 public:
  CostBelow(const Ranks& ranks, std::span<const PHKey> keys, std::span<const double> cost)
      : ranks_(ranks), keys_(keys), prefix_(keys.size() + 1, 0.0) {
    std::partial_sum(cost.begin(), cost.end(), prefix_.begin() + 1);
  }
  std::vector<double> operator()(std::span<const PHKey> at) const {
    std::vector<double> below(at.size());
    for (std::size_t r = 0; r < at.size(); ++r)
      below[r] = prefix_[std::lower_bound(keys_.begin(), keys_.end(), at[r]) - keys_.begin()];
    ranks_.sum_each(below);
    ranks_.broadcast(below);
    return below;
  }
  double total() const {
    double t = prefix_.back();
    ranks_.sum_each(std::span<double>(&t, 1));
    ranks_.broadcast(std::span<double>(&t, 1));
    return t;
  }

 private:
  const Ranks& ranks_;
  std::span<const PHKey> keys_;
  std::vector<double> prefix_;
};

// Refines each guess to the smallest key whose global cost below reaches the target, by
// bisection over the keys between the guess and its neighbouring guesses (or the whole range).
std::vector<PHKey> refined_splitters(const CostBelow& cost_below, std::vector<PHKey> guess,
                                     int ranks) {
  constexpr PHKey key_end = PHKey{1} << (3 * ph_bits);
  const double total = cost_below.total();
  const std::size_t n = guess.size();
  std::vector<double> target(n);
  for (std::size_t r = 0; r < n; ++r) target[r] = total * static_cast<double>(r + 1) / ranks;
  // Invariant: cost_below(lo) < target <= cost_below(hi), or lo = hi = 0 for a zero target.
  std::vector<PHKey> lo(n, 0), hi(n, key_end);
  const std::vector<double> at_guess = cost_below(guess);
  for (std::size_t r = 0; r < n; ++r) (at_guess[r] >= target[r] ? hi[r] : lo[r]) = guess[r];
  for (std::size_t r = 0; r < n; ++r)
    if (target[r] <= 0.0) lo[r] = hi[r] = 0;
  for (;;) {
    std::vector<PHKey> mid(n);
    bool open = false;
    for (std::size_t r = 0; r < n; ++r) {
      mid[r] = lo[r] + (hi[r] - lo[r]) / 2;
      open |= hi[r] - lo[r] > 1;
    }
    if (!open) return hi;
    const std::vector<double> at_mid = cost_below(mid);
    for (std::size_t r = 0; r < n; ++r)
      if (hi[r] - lo[r] > 1) (at_mid[r] >= target[r] ? hi[r] : lo[r]) = mid[r];
  }
}

}  // namespace

std::vector<PHKey> equal_cost_splitters(const Ranks& ranks, std::span<const PHKey> keys,
                                        std::span<const double> cost, int samples_per_rank) {
  if (ranks.size() == 1) return {};
  const std::vector<Sample> all =
      gather_samples(ranks, local_samples(keys, cost, samples_per_rank));
  return refined_splitters(CostBelow(ranks, keys, cost), sampled_splitters(all, ranks.size()),
                           ranks.size());
}

int owner_of(PHKey key, std::span<const PHKey> splitters) {
  return static_cast<int>(std::upper_bound(splitters.begin(), splitters.end(), key) -
                          splitters.begin());
}

}  // namespace psph
