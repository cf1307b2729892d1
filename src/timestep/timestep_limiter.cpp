#include "psph/timestep/timestep_limiter.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "psph/hydro/parallel_threshold.hpp"
#include "psph/tree/kept_neighbourhoods.hpp"
#include "psph/tree/symmetric_neighbourhoods.hpp"

namespace psph {
namespace {

template <class T>
void atomic_min(T& target, T value) {
  std::atomic_ref<T> ref(target);
  T current = ref.load(std::memory_order_relaxed);
  while (value < current && !ref.compare_exchange_weak(current, value, std::memory_order_relaxed)) {
  }
}

struct BinRange {
  int lowest, highest;
};

// The smallest and largest bin any particle can be compared with: the requested bins of the
// active particles and the current bins of the others.
BinRange bin_range(std::span<const int> compared) {
  BinRange r{std::numeric_limits<int>::max(), std::numeric_limits<int>::min()};
  for (const int b : compared) r = {std::min(r.lowest, b), std::max(r.highest, b)};
  return r;
}

// The scatter pass of active particle i (its gathered bin g) over neighbour j: an active owned j
// more than L above g is lowered to g + L; an inactive owned j whose step ends after g's is to
// wake then if it is more than L above, or if i's signal velocity exceeds j's, from j's last
// force computation, by more than the factor 2^L: a shock or a hot flow has reached j within its
// step, which j's own step, chosen before, cannot follow (the condition SWIFT's limiter uses;
// Durier & Dalla Vecchia 2012 wake on the step ratio only). Ghost neighbours are their owners'
// business.
struct Scatter {
  const ParticleSteps& steps;
  std::span<const int> slot, gathered;
  std::span<const double> vsig;
  std::span<int> bins;
  std::span<Tick> wake;
  std::size_t owned;
  Tick ti;
  int L;

  void operator()(std::uint32_t i, int g, std::uint32_t j) const {
    if (j >= owned) return;
    const int limit = g + L;
    const int s = slot[j];
    if (s >= 0) {
      if (gathered[j] > limit) atomic_min(bins[s], limit);
    } else if ((steps.bin[j] > limit || vsig[i] > std::ldexp(vsig[j], L)) &&
               steps.end[j] > ti + Timeline::step(g)) {
      atomic_min(wake[j], ti + Timeline::step(g));
    }
  }
};

// A lower bound of every own bin present, owned or ghost: the bin of the shortest own step (bins
// grow with the step), 0 if that is below a tick. It only decides which particles the gather
// searches, so a bound below the true lowest bin costs searches, never a result.
int lowest_own_bin(const OwnSteps& own) {
  if (own.dt.empty()) return 0;
  return std::max(own.timeline.bin_for(*std::min_element(own.dt.begin(), own.dt.end())), 0);
}

// The smallest signal velocity of any particle, owned or ghost.
double lowest_signal_velocity(std::span<const double> vsig) {
  return vsig.empty() ? 0.0 : *std::min_element(vsig.begin(), vsig.end());
}

}  // namespace

// Lowers bins[k] to at most L above the bin of every neighbour of active[k] and to the own bin
// of every neighbour whose own step is within a factor 2 of its own (OwnSteps), recording the
// neighbours for the scatter pass where it can act (a bin more than L above, or a signal velocity
// more than 2^L times, some present). A particle whose bin is within L of every bin present, no
// larger than every own bin present, and whose signal velocity is within 2^L of every one
// present (so that neither pass can change anything through it) skips its neighbour search: in
// a flow with a narrow range of bins and signal velocities (a shock tube) that is most particles.
// The neighbourhoods `kept` holds are read there, not searched, and not copied for the scatter.
void TimestepLimiter::gather(const Octree& tree, const Particles& p, std::span<const int> compared,
                             std::span<const double> vsig, const OwnSteps& own,
                             std::span<const std::uint32_t> active, int L, std::span<int> bins,
                             const KeptNeighbourhoods* kept) {
  const std::vector<int> requested(bins.begin(), bins.end());
  const BinRange range = bin_range(compared);
  const int lowest_own = lowest_own_bin(own);
  highest_ = range.highest;
  wakes_by_vsig_ = std::ldexp(lowest_signal_velocity(vsig), L);
  const double tick = own.timeline.tick();
  std::vector<std::uint32_t> searched;
  scatters_.assign(active.size(), 0);
  for (std::size_t k = 0; k < active.size(); ++k) {
    if (requested[k] - L > range.lowest || requested[k] + L < range.highest ||
        requested[k] > lowest_own || vsig[active[k]] > wakes_by_vsig_)
      searched.push_back(active[k]);
  }
  searched_share_ = active.empty() ? 0.0 : static_cast<double>(searched.size()) / active.size();
  for_each_symmetric_index_list(tree, p, searched, kept, [&](std::uint32_t i,
                                                              std::span<const std::uint32_t> n) {
    const auto k = static_cast<std::size_t>(slot_[i]);
    // Bins grow with the step, so the lowest bin shared is that of the shortest step shared
    // (one bin_for per particle, not per pair); steps below a tick have no bin and are not.
    int lowest = std::numeric_limits<int>::max() - L;
    double shortest_shared = HUGE_VAL;
    for (const std::uint32_t j : n) {
      if (j == i) continue;
      lowest = std::min(lowest, compared[j]);
      if (own.dt[i] < 2.0 * own.dt[j] && own.dt[j] >= tick)
        shortest_shared = std::min(shortest_shared, own.dt[j]);
    }
    const int shared = shortest_shared == HUGE_VAL
                           ? requested[k]
                           : std::min(requested[k], own.timeline.bin_for(shortest_shared));
    bins[k] = std::min(shared, lowest + L);
    if (!scatter_acts(bins[k], vsig[i], L)) return;
    scatters_[k] = 1;
    if (kept && kept->holds(i)) return;  // the scatter pass reads it there
    neighbours_[k].assign(n.begin(), n.end());
  });
}

// The active ghosts' part of the scatter pass, over their owned neighbours. A ghost whose
// gathered bin is within L of every bin present and whose signal velocity is within 2^L of
// every one present changes nothing and is skipped.
void TimestepLimiter::scatter_from_ghosts(const Octree& tree, const Particles& p,
                                          const ParticleSteps& steps, const GhostSteps& ghosts,
                                          std::span<const int> gathered,
                                          std::span<const double> vsig, Tick ti, int L,
                                          std::span<int> bins, std::span<Tick> wake) const {
  const Scatter scatter{steps, slot_, gathered, vsig, bins, wake, ghosts.owned_of(p.size()), ti, L};
  std::vector<std::uint32_t> searched;
  for (const std::uint32_t i : ghosts.active)
    if (scatter_acts(gathered[i], vsig[i], L)) searched.push_back(i);
  for_each_symmetric_neighbourhood(tree, p, searched, [&](std::uint32_t i, const NeighbourList& n) {
    for (std::size_t m = 0; m < n.size(); ++m) scatter(i, gathered[i], n.index[m]);
  });
}

std::vector<WakeUp> TimestepLimiter::apply(const Octree& tree, const Particles& p,
                                           const ParticleSteps& steps,
                                           std::span<const std::uint32_t> active, Tick ti, int L,
                                           std::span<int> bins, const OwnSteps& own,
                                           const GhostSteps& ghosts,
                                           const KeptNeighbourhoods* kept) {
  const std::size_t owned = ghosts.owned_of(p.size());
  slot_.assign(p.size(), -1);
  for (std::size_t k = 0; k < active.size(); ++k) slot_[active[k]] = static_cast<int>(k);
  for (const std::uint32_t g : ghosts.active) slot_[g] = static_cast<int>(active.size());
  std::vector<int> compared(steps.bin.begin(), steps.bin.end());
  for (std::size_t k = 0; k < active.size(); ++k) compared[active[k]] = bins[k];
  ghosts.share_values(compared);
  std::vector<double> vsig(p.vsig_max.begin(), p.vsig_max.end());
  ghosts.share_values(vsig);
  neighbours_.resize(active.size());
  gather(tree, p, compared, vsig, own, active, L, bins, kept);
  std::vector<int> gathered = std::move(compared);
  for (std::size_t k = 0; k < active.size(); ++k) gathered[active[k]] = bins[k];
  ghosts.share_values(gathered);
  std::vector<Tick> wake(owned, std::numeric_limits<Tick>::max());
  const Scatter scatter{steps, slot_, gathered, vsig, bins, wake, owned, ti, L};
  const auto n = static_cast<std::int64_t>(active.size());
#pragma omp parallel for schedule(dynamic, 64) if (n >= min_parallel_neighbour_loop)
  for (std::int64_t k = 0; k < n; ++k) {
    if (scatters_[k] == 0) continue;
    const std::uint32_t i = active[k];
    const bool held = kept && kept->holds(i);
    const std::span<const std::uint32_t> neighbourhood = held ? kept->of(i) : neighbours_[k];
    for (const std::uint32_t j : neighbourhood)
      if (j != i) scatter(i, gathered[i], j);
  }
  scatter_from_ghosts(tree, p, steps, ghosts, gathered, vsig, ti, L, bins, wake);
  std::vector<WakeUp> wake_ups;
  for (std::size_t j = 0; j < wake.size(); ++j)
    if (wake[j] < steps.end[j]) wake_ups.push_back({static_cast<std::uint32_t>(j), wake[j]});
  return wake_ups;
}

}  // namespace psph
