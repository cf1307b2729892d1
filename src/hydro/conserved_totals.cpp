#include "psph/hydro/conserved_totals.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "psph/hydro/formulation.hpp"
#include "psph/hydro/parallel_threshold.hpp"

namespace psph {
namespace {

// Particles per block of the totals: each block is summed in index order and the blocks in block
// order, so the totals do not depend on the number of threads.
constexpr std::size_t totals_block = 4096;

// Adds particle i's share to t, with u and A as the formulation of Volume defines them.
template <class Volume>
void add_particle(ConservedTotals& t, const Particles& p, std::size_t i, const GasLaw& gas) {
  const double m = p.mass[i];
  const std::array<double, 3> v{p.vel_pred[0][i], p.vel_pred[1][i], p.vel_pred[2][i]};
  const std::array<double, 3> r{p.pos[0][i], p.pos[1][i], p.pos[2][i]};
  t.kinetic += 0.5 * m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  t.thermal += m * Volume::internal_energy_of(p, i, gas);
  for (int a = 0; a < 3; ++a) t.momentum[a] += m * v[a];
  t.angular_momentum[0] += m * (r[1] * v[2] - r[2] * v[1]);
  t.angular_momentum[1] += m * (r[2] * v[0] - r[0] * v[2]);
  t.angular_momentum[2] += m * (r[0] * v[1] - r[1] * v[0]);
  t.entropy += m * Volume::entropy_of(p, i, gas);
}

void add_totals(ConservedTotals& t, const ConservedTotals& o) {
  t.kinetic += o.kinetic;
  t.thermal += o.thermal;
  t.entropy += o.entropy;
  for (int a = 0; a < 3; ++a) {
    t.momentum[a] += o.momentum[a];
    t.angular_momentum[a] += o.angular_momentum[a];
  }
}

// The sums of each block of totals_block particles of [0, owned).
template <class Volume>
std::vector<ConservedTotals> block_totals(const Particles& p, const GasLaw& gas,
                                          std::size_t owned) {
  const auto blocks = static_cast<std::int64_t>((owned + totals_block - 1) / totals_block);
  std::vector<ConservedTotals> part(static_cast<std::size_t>(blocks));
#pragma omp parallel for schedule(static) if (owned >= min_parallel_particles)
  for (std::int64_t b = 0; b < blocks; ++b) {
    const std::size_t end = std::min(owned, static_cast<std::size_t>(b + 1) * totals_block);
    for (std::size_t i = static_cast<std::size_t>(b) * totals_block; i < end; ++i)
      add_particle<Volume>(part[b], p, i, gas);
  }
  return part;
}

}  // namespace

ConservedTotals conserved_totals(const Particles& p, const HydroConfig& cfg, std::size_t owned) {
  owned = std::min(owned, p.size());
  const std::vector<ConservedTotals> part = dispatch_volume(cfg.formulation, [&](auto volume) {
    return block_totals<typename decltype(volume)::type>(p, cfg.gas(), owned);
  });
  ConservedTotals t;
  for (const ConservedTotals& block : part) add_totals(t, block);
  t.total = t.kinetic + t.thermal;
  return t;
}

ConservedTotals summed_over_ranks(const ConservedTotals& local, const Reductions& reductions) {
  const auto& [k, th, pot, tot, mom, ang, s] = local;
  std::array<double, 10> v{k, th, mom[0], mom[1], mom[2], ang[0], ang[1], ang[2], s, pot};
  reductions.sum_each(v);
  ConservedTotals t{.kinetic = v[0], .thermal = v[1], .potential = v[9],
                    .total = v[0] + v[1] + v[9], .momentum = {v[2], v[3], v[4]},
                    .angular_momentum = {v[5], v[6], v[7]}, .entropy = v[8]};
  return t;
}

}  // namespace psph
