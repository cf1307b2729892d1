#include "psph/hydro/energy_injection.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <cstring>
#include <span>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <tuple>

#include <fmt/format.h>

#include "psph/core/error.hpp"
#include "psph/hydro/formulation.hpp"
#include "psph/kernels/kernel.hpp"

namespace psph {
namespace {

// Sort key of a particle: quantised distance^2, quantised max-norm offset, ID; and its distance.
struct Rank {
  long long r2, chebyshev;
  std::uint64_t id;
  double r;
  std::uint32_t index;
  bool operator<(const Rank& o) const {
    return std::tie(r2, chebyshev, id) < std::tie(o.r2, o.chebyshev, o.id);
  }
};

std::vector<Rank> ranks_about(const Particles& p, std::size_t owned, const Box& box,
                              const std::array<double, 3>& x) {
  const double diag2 = box.size[0] * box.size[0] + box.size[1] * box.size[1] +
                       box.size[2] * box.size[2];
  const double quantum2 = 1e-12 * diag2, quantum = std::sqrt(quantum2);
  std::vector<Rank> ranks(owned);
  for (std::size_t i = 0; i < owned; ++i) {
    double r2 = 0.0, cheb = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double d = box.wrap(p.pos[a][i] - x[a], a);
      r2 += d * d;
      cheb = std::max(cheb, std::abs(d));
    }
    ranks[i] = {std::llround(r2 / quantum2), std::llround(cheb / quantum), p.id[i], std::sqrt(r2),
                static_cast<std::uint32_t>(i)};
  }
  return ranks;
}

// The nearest particles of every rank: this rank's ranks (its first `count` in order) and the
// global first `count` in order, the same on every rank.
struct Nearest {
  std::vector<Rank> local, global;
};

Nearest nearest(const Particles& p, std::size_t owned, const Box& box,
                const std::array<double, 3>& x, std::size_t count, const Reductions& reductions) {
  const long long total = reductions.sum(static_cast<long long>(owned));
  if (count > static_cast<std::size_t>(total))
    throw InputError(fmt::format("InjectionParticles {} exceeds the number of particles {}",
                                 count, total));
  Nearest n{ranks_about(p, owned, box, x), {}};
  const std::size_t mine = std::min(count, n.local.size());
  std::partial_sort(n.local.begin(), n.local.begin() + static_cast<std::ptrdiff_t>(mine),
                    n.local.end());
  const std::vector<std::byte> all = reductions.all_gather(
      std::as_bytes(std::span<const Rank>(n.local.data(), mine)));
  n.global.resize(all.size() / sizeof(Rank));
  std::memcpy(n.global.data(), all.data(), all.size());
  std::sort(n.global.begin(), n.global.end());
  n.global.resize(count);
  return n;
}

// Shares e_k of the energy: equal, or W(r_k, H) with H the distance of the nearest particle
// beyond the selected ones (so that every selected particle has a positive share).
std::vector<double> energy_shares(const Nearest& n, const Injection& inj, KernelType kernel,
                                  const Reductions& reductions) {
  const std::size_t count = inj.count;
  std::vector<double> share(count, inj.energy / static_cast<double>(count));
  if (inj.shape == InjectionShape::tophat) return share;
  double support = std::numeric_limits<double>::infinity();
  for (const Rank& r : n.local)
    if (r.r2 > n.global[count - 1].r2) support = std::min(support, r.r);
  support = reductions.min(support);
  if (!std::isfinite(support))
    throw InputError("InjectionShape kernel: no particle lies beyond the InjectionParticles "
                     "nearest the centre, so the kernel support is undefined");
  double total = 0.0;
  dispatch_kernel(kernel, [&](auto k) {
    for (std::size_t j = 0; j < count; ++j)
      total += share[j] = kernel_w<decltype(k)>(n.global[j].r, 1.0 / support);
  });
  for (double& e : share) e *= inj.energy / total;
  return share;
}

// E_th = sum m u over this rank's particles, summed over ranks.
template <class Volume>
double thermal_energy(const Particles& p, std::size_t owned, const GasLaw& gas,
                      const Reductions& reductions) {
  double e = 0.0;
  for (std::size_t i = 0; i < owned; ++i) e += p.mass[i] * Volume::internal_energy_of(p, i, gas);
  return reductions.sum(e);
}

// F(lambda) = E_th(A0 + lambda dA) - (E_th,before + E) for the heated particles.
template <class Volume>
struct EnergyResidual {
  Particles& p;
  const std::vector<std::uint32_t>& heated;
  std::vector<double> a0, da;
  const std::function<void()>& update_density;
  const Reductions& reductions;
  std::size_t owned;
  double target;
  GasLaw gas;
  double last_lambda = std::numeric_limits<double>::quiet_NaN(), last_residual = 0.0;
  int updates = 0;

  double operator()(double lambda) {
    for (std::size_t k = 0; k < heated.size(); ++k)
      Volume::evolved_field.of(p)[heated[k]] = p.thermal_pred[heated[k]] = a0[k] + lambda * da[k];
    update_density();
    ++updates;
    last_lambda = lambda;
    return last_residual = thermal_energy<Volume>(p, owned, gas, reductions) - target;
  }
};

template <class Residual>
double residual_at(double lambda, void* f) { return (*static_cast<Residual*>(f))(lambda); }

// Brent's method (GSL) on [lo, hi] with F(lo) < 0 < F(hi), to |F| <= tol or a collapsed bracket.
template <class Residual>
double solve_lambda(Residual& f, double lo, double hi, double tol) {
  using Solver = std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)>;
  const Solver solver(gsl_root_fsolver_alloc(gsl_root_fsolver_brent), gsl_root_fsolver_free);
  gsl_function fn{&residual_at<Residual>, &f};
  gsl_root_fsolver_set(solver.get(), &fn, lo, hi);
  for (int iteration = 0; iteration < 100; ++iteration) {
    gsl_root_fsolver_iterate(solver.get());
    const double lambda = gsl_root_fsolver_root(solver.get());
    const double a = gsl_root_fsolver_x_lower(solver.get());
    const double b = gsl_root_fsolver_x_upper(solver.get());
    const double residual = std::abs(f.last_lambda == lambda ? f.last_residual : f(lambda));
    if (residual <= tol || gsl_root_test_interval(a, b, 0.0, 1e-15) == GSL_SUCCESS) return lambda;
  }
  throw RunError(fmt::format("energy injection: the entropy scale lambda did not converge in "
                             "[{:.9g}, {:.9g}]", gsl_root_fsolver_x_lower(solver.get()),
                             gsl_root_fsolver_x_upper(solver.get())));
}

// Brackets the root of the increasing F from lambda = 1 (F(0) = -E < 0) and solves for it.
template <class Residual>
double bracket_and_solve(Residual& f, double energy) {
  const double tol = 1e-12 * energy;
  const double f1 = f(1.0);
  if (std::abs(f1) <= tol) return 1.0;
  double lo = 0.0, hi = 1.0;
  if (f1 < 0.0) {
    for (lo = 1.0, hi = 2.0; f(hi) < 0.0; lo = hi, hi *= 2.0)
      if (hi > 1e12) throw RunError("energy injection: no entropy scale reaches the energy");
  }
  return solve_lambda(f, lo, hi, tol);
}

// The heated particles owned here (nearest first) and their indices k in the global order.
void heated_here(const Nearest& n, InjectionResult& result, std::vector<std::size_t>& order) {
  const auto count = static_cast<std::ptrdiff_t>(std::min(n.global.size(), n.local.size()));
  const std::vector<Rank> mine(n.local.begin(), n.local.begin() + count);
  for (std::size_t k = 0; k < n.global.size(); ++k) {
    const auto it = std::lower_bound(mine.begin(), mine.end(), n.global[k]);
    if (it != mine.end() && it->id == n.global[k].id) {
      result.particles.push_back(it->index);
      order.push_back(k);
    }
  }
}

// Adds the shares share[global_k[k]] to the heated particles result.particles[k] for the
// formulation of Volume (energy: their sum), and fills the rest of result.
template <class Volume>
void heat(Particles& p, const HydroConfig& cfg, const std::vector<double>& share,
          const std::vector<std::size_t>& global_k, double energy,
          const std::function<void()>& update_density, const Reductions& reductions,
          std::size_t owned, InjectionResult& result) {
  const GasLaw gas = cfg.gas();
  const double before = thermal_energy<Volume>(p, owned, gas, reductions);
  EnergyResidual<Volume> f{p, result.particles, {}, {}, update_density, reductions, owned,
                           before + energy, gas};
  for (std::size_t k = 0; k < result.particles.size(); ++k) {
    const std::uint32_t i = result.particles[k];
    f.a0.push_back(p.thermal_pred[i]);
    const double du = share[global_k[k]] / p.mass[i];
    const double rho_bar = Volume::rho_bar(p.mass[i], p.weight[i], p.y[i]);
    f.da.push_back(Volume::thermal_change(gas, du, rho_bar));
  }
  if constexpr (Volume::evolves == ThermalVariable::energy) {  // exact: E_th = sum m u
    for (std::size_t k = 0; k < result.particles.size(); ++k) {
      const std::uint32_t i = result.particles[k];
      Volume::evolved_field.of(p)[i] = p.thermal_pred[i] = f.a0[k] + f.da[k];
    }
    update_density();
    result.density_updates = 1;
  } else {
    result.lambda = bracket_and_solve(f, energy);
    if (f.last_lambda != result.lambda) f(result.lambda);
    result.density_updates = f.updates;
  }
  result.relative_error =
      (thermal_energy<Volume>(p, owned, gas, reductions) - before - energy) / energy;
}

}  // namespace

InjectionResult inject_energy(Particles& p, const HydroConfig& cfg, const Box& box,
                              const Injection& inj, const std::function<void()>& update_density,
                              const Reductions& reductions, std::size_t owned) {
  owned = std::min(owned, p.size());
  const Nearest n = nearest(p, owned, box, inj.centre, inj.count, reductions);
  const std::vector<double> share = energy_shares(n, inj, cfg.kernel, reductions);
  InjectionResult result;
  std::vector<std::size_t> global_k;
  heated_here(n, result, global_k);
  dispatch_volume(cfg.formulation, [&](auto volume) {
    heat<typename decltype(volume)::type>(p, cfg, share, global_k, inj.energy, update_density,
                                          reductions, owned, result);
  });
  return result;
}

}  // namespace psph
