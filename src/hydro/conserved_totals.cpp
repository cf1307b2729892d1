#include "psph/hydro/conserved_totals.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "psph/hydro/parallel_threshold.hpp"

namespace psph {

double consistent_internal_energy(const Particles& p, std::size_t i, const GasLaw& gas) {
  const double dV = p.weight[i] / p.y[i];  // Hopkins 2012 eq. 8: dV = x / y
  return gas.specific_energy(p.pressure[i], dV, p.mass[i]);
}

namespace {

// Particles per block of the totals: each block is summed in index order and the blocks in block
// order, so the totals do not depend on the number of threads.
constexpr std::size_t totals_block = 4096;

// Adds particle i's share to t. A_i = P_i (dV_i / m_i)^gamma is, for the entropy formulations,
// the evolved A that P_i was computed from (consistent_pressure), so thermal_pred stands for it.
void add_particle(ConservedTotals& t, const Particles& p, std::size_t i, const GasLaw& gas,
                  bool entropy_evolved) {
  const double m = p.mass[i];
  const std::array<double, 3> v{p.vel_pred[0][i], p.vel_pred[1][i], p.vel_pred[2][i]};
  const std::array<double, 3> r{p.pos[0][i], p.pos[1][i], p.pos[2][i]};
  t.kinetic += 0.5 * m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  t.thermal += m * consistent_internal_energy(p, i, gas);
  for (int a = 0; a < 3; ++a) t.momentum[a] += m * v[a];
  t.angular_momentum[0] += m * (r[1] * v[2] - r[2] * v[1]);
  t.angular_momentum[1] += m * (r[2] * v[0] - r[0] * v[2]);
  t.angular_momentum[2] += m * (r[0] * v[1] - r[1] * v[0]);
  const double dV_over_m = p.weight[i] / (p.y[i] * m);
  t.entropy += m * (entropy_evolved ? p.thermal_pred[i]
                                    : p.pressure[i] * std::pow(dV_over_m, gas.gamma));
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

}  // namespace

ConservedTotals conserved_totals(const Particles& p, const HydroConfig& cfg, std::size_t owned) {
  owned = std::min(owned, p.size());
  const bool entropy_evolved = evolved_variable(cfg.formulation) == ThermalVariable::entropy;
  const GasLaw gas = cfg.gas();
  const auto blocks = static_cast<std::int64_t>((owned + totals_block - 1) / totals_block);
  std::vector<ConservedTotals> part(static_cast<std::size_t>(blocks));
#pragma omp parallel for schedule(static) if (owned >= min_parallel_particles)
  for (std::int64_t b = 0; b < blocks; ++b) {
    const std::size_t end = std::min(owned, static_cast<std::size_t>(b + 1) * totals_block);
    for (std::size_t i = static_cast<std::size_t>(b) * totals_block; i < end; ++i)
      add_particle(part[b], p, i, gas, entropy_evolved);
  }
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
