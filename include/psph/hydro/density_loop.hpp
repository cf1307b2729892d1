#pragma once
// The density loop, one template for every formulation and kernel. Per active particle i:
// solve the h constraint (Hopkins 2012 eq. 3) on a cached candidate list, then the kernel sums
// y_i, ytilde_i, their h-derivatives and the grad-h factor a_i (docs/equations.md), the kernel mass
// density rho_i (§3.4), P_i and c_i consistent with the evolved variable, div v and |curl v|;
// with ArtViscScheme cullen-dehnen also the shock indicator, which raises alpha_i.
// Reads the predicted state (vel_pred, thermal_pred), so x_j uses the current u_j or A_j.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <iterator>
#include <span>
#include <vector>

#include <fmt/format.h>

#include "psph/core/error.hpp"
#include "psph/core/particles.hpp"
#include "psph/core/vector_clones.hpp"
#include "psph/hydro/formulation.hpp"
#include "psph/hydro/pair_terms.hpp"
#include "psph/hydro/parallel_threshold.hpp"
#include "psph/hydro/smoothing_length.hpp"
#include "psph/hydro/viscosity_switch.hpp"
#include "psph/kernels/kernel.hpp"
#include "psph/tree/leaf_groups.hpp"
#include "psph/tree/neighbour_block.hpp"
#include "psph/tree/octree.hpp"

namespace psph {

// What the Cullen & Dehnen (2010) shock indicator adds to the sums (viscosity_switch.hpp).
struct ShockSums {
  VelocityGradient grad_v{};  // rho_i V_i, V_ab = dv_b/dx_a
  double div_a = 0.0;         // rho_i div a_i, from the accelerations of the last force loop
  double approach = 0.0;      // max_j max(-w_ij, 0), w_ij = v_ij . r_ij / r_ij
};

// Kernel sums of one particle at its final h; y, ytilde, rho carry the factor h^-3.
struct DensitySums {
  double y = 0.0, ytilde = 0.0, rho = 0.0;
  double y_rate = 0.0;     // sum_j m_j dthermal_dt_j W_ij (times weight_rate_factor: dy/dt)
  double dy = 0.0;         // sum_j x_j (3 w + q w'), so that h dy/dh = -h^-3 dy
  double dytilde_q = 0.0;  // sum_j xtilde_j q w', so that 3 ytilde + h dytilde/dh = -h^-3 dytilde_q
  double div = 0.0;        // rho_i div v_i
  std::array<double, 3> curl{};  // rho_i curl v_i
  ShockSums shock;         // filled only for ArtViscScheme cullen-dehnen
};

namespace density_detail {

// Candidates are gathered out to this multiple of h (1.05^3 = 1.16 times the neighbours); h
// rarely grows more than that in one step (the prediction carries it,
// state_prediction.hpp), else the list is re-gathered.
inline constexpr double search_margin = 1.05;

}  // namespace density_detail

// x_i of the particles `which` from their predicted thermal state. The density loop needs x_j of
// every neighbour, active or not: it computes them for its own particles, and the kernel-sum
// prediction keeps them for the rest (state_prediction.hpp), so a step costs what its
// active particles cost (HydroSolver::density says who must refresh what).
template <class Form>
void compute_weights(Particles& p, double gamma, std::span<const std::uint32_t> which) {
  const auto n = static_cast<std::int64_t>(which.size());
#pragma omp parallel for schedule(static) if (n >= min_parallel_particles)
  for (std::int64_t k = 0; k < n; ++k) {
    const std::uint32_t i = which[k];
    p.weight[i] = Form::volume::weight(p.mass[i], p.thermal_pred[i], gamma);
  }
}

namespace density_detail {

// Candidates of particle i within radius: from the block of its leaf chunk while that reaches so
// far (the same particles in the same order as a tree walk from x_i), else from a walk of its own.
template <class Form>
void gather_candidates(const Octree& tree, const Particles& p, std::uint32_t i, double radius,
                       const NeighbourBlock& block, NeighbourCandidates& c) {
  c.radius = radius;
  const std::array<double, 3> x{p.pos[0][i], p.pos[1][i], p.pos[2][i]};
  if (radius <= block.reach) {
    select_within(tree.box(), block, x, radius, c.list);
  } else {
    c.list.clear();
    tree.for_each_within(
        x, radius, [&c](std::uint32_t j, const Vec3& d, double r2) { c.list.push(j, d, r2); });
  }
  const double* const weight = p.weight.data();
  c.finish([weight](std::uint32_t j) { return Form::h_weight::tilde(weight[j]); });
}

// Solves the constraint of particle i starting from p.h[i]; re-gathers if h leaves the list.
template <class Form, class K>
HStatus solve_h(const Octree& tree, const Particles& p, std::uint32_t i, const HydroConfig& cfg,
                const NeighbourBlock& block, NeighbourCandidates& c, SmoothingLengthSearch& s) {
  s = SmoothingLengthSearch{.h = p.h[i]};
  if (!(s.h > 0.0) || !std::isfinite(s.h)) return HStatus::failed;
  const double xtilde_i = Form::h_weight::tilde(p.weight[i]);
  HStatus status = HStatus::needs_wider_search;
  while (status == HStatus::needs_wider_search) {
    gather_candidates<Form>(tree, p, i, search_margin * s.h, block, c);
    status = s.template iterate<K>(c, xtilde_i, cfg.num_ngb, cfg.max_ngb_deviation);
  }
  return status;
}

// The Cullen & Dehnen (2010) sums (ShockSums) over the candidates within h: the full gradient
// tensor, div a and the approach speed; g = m_j w'(q) / r as kernel_sums() gives it.
inline void add_shock_terms(const Particles& p, std::uint32_t i, const NeighbourCandidates& c,
                            double h_inv, std::span<const double> g, ShockSums& s) {
  for (std::size_t m = 0; m < c.size(); ++m) {
    if (!(c.r[m] * h_inv < 1.0) || c.r[m] == 0.0) continue;  // the lanes kernel_sums() masks
    const std::uint32_t j = c.list.index[m];
    const std::array<double, 3> dx{c.list.dx[m], c.list.dy[m], c.list.dz[m]};
    std::array<double, 3> dv{}, da{};
    for (int a = 0; a < 3; ++a)
      dv[a] = p.vel_pred[a][j] - p.vel_pred[a][i], da[a] = p.acc[a][j] - p.acc[a][i];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) s.grad_v[3 * a + b] += g[m] * dv[b] * dx[a];
    s.div_a += g[m] * (da[0] * dx[0] + da[1] * dx[1] + da[2] * dx[2]);
    const double w = -(dv[0] * dx[0] + dv[1] * dx[1] + dv[2] * dx[2]) / c.r[m];  // v_ij . r_ij / r
    s.approach = std::max(s.approach, -w);
  }
}

// Scales the velocity sums by h^-4 (grad W = w'(q) h^-4 dx / r); div and curl from the tensor.
template <bool Shock>
inline void finish_velocity_terms(double h_inv4, DensitySums& s) {
  if constexpr (Shock) {
    for (double& v : s.shock.grad_v) v *= h_inv4;
    s.shock.div_a *= h_inv4;
    const VelocityGradient& v = s.shock.grad_v;
    s.div = v[0] + v[4] + v[8];
    s.curl = {v[5] - v[7], v[6] - v[2], v[1] - v[3]};  // (curl v)_a = eps_abc dv_c/dx_b
  } else {
    s.div *= h_inv4;
    for (double& cc : s.curl) cc *= h_inv4;
  }
}

// The sums of DensitySums over the candidates within h (docs/equations.md, volumes). Velocity
// derivatives are the standard SPH estimates, e.g. div v_i = (1/rho_i) sum_j m_j (v_j - v_i) .
// grad_i W_ij(h_i) and curl v_i = (1/rho_i) sum_j m_j (v_j - v_i) x grad_i W_ij(h_i) (Monaghan
// 1992, ARA&A 30, 543, §2); the tensor V and div a likewise. One vectorised pass: candidates
// beyond h are masked lanes (kernel at q = 0, dropped); g_m = m_j w' / r kept in `g` (scratch).
template <class Form, class K, bool Shock>
PSPH_VECTOR_CLONES
DensitySums kernel_sums(const Particles& p, std::uint32_t i, const NeighbourCandidates& c,
                        double h, std::vector<double>& g) {
  const double h_inv = 1.0 / h;
  const double vx = p.vel_pred[0][i], vy = p.vel_pred[1][i], vz = p.vel_pred[2][i];
  const std::size_t n = c.size();
  if (g.size() < n) g.resize(n);
  const std::uint32_t* const index = c.list.index.data();
  const double *const r = c.r.data(), *const xtilde = c.xtilde.data();
  const double *const dx = c.list.dx.data(), *const dy = c.list.dy.data(),
               *const dz = c.list.dz.data();
  const double *const weight = p.weight.data(), *const mass = p.mass.data(),
               *const rate = p.dthermal_dt.data();
  const double *const v0 = p.vel_pred[0].data(), *const v1 = p.vel_pred[1].data(),
               *const v2 = p.vel_pred[2].data();
  double* const g_out = g.data();
  double y = 0.0, yt = 0.0, rho = 0.0, yr = 0.0, dyh = 0.0, dyt = 0.0, div = 0.0, c0 = 0.0,
         c1 = 0.0, c2 = 0.0;
#pragma omp simd reduction(+ : y, yt, rho, yr, dyh, dyt, div, c0, c1, c2)
  for (std::size_t m = 0; m < n; ++m) {
    const double q = r[m] * h_inv;
    const bool inside = q < 1.0;
    const double qk = inside ? q : 0.0;
    const double w_k = K::w(qk), dw_k = K::dw_dq(qk);
    const double w = inside ? w_k : 0.0, dw = inside ? dw_k : 0.0;
    const std::uint32_t j = index[m];
    const double x_j = weight[j], m_j = mass[j], xt_j = xtilde[m];
    y += x_j * w, yt += xt_j * w, rho += m_j * w;
    if constexpr (Form::volume::weight_changes) yr += m_j * rate[j] * w;
    dyh += x_j * (3.0 * w + qk * dw), dyt += xt_j * qk * dw;
    const bool apart = r[m] > 0.0;
    const double gm = m_j * dw / (apart ? r[m] : 1.0);
    const double gj = apart ? gm : 0.0;
    g_out[m] = gj;
    const double ux = v0[j] - vx, uy = v1[j] - vy, uz = v2[j] - vz;
    div += gj * (ux * dx[m] + uy * dy[m] + uz * dz[m]);
    c0 += gj * (uz * dy[m] - uy * dz[m]);
    c1 += gj * (ux * dz[m] - uz * dx[m]);
    c2 += gj * (uy * dx[m] - ux * dy[m]);
  }
  DensitySums s;
  s.y = y, s.ytilde = yt, s.rho = rho, s.y_rate = yr, s.dy = dyh, s.dytilde_q = dyt;
  s.div = div, s.curl = {c0, c1, c2};
  if constexpr (Shock) add_shock_terms(p, i, c, h_inv, std::span<const double>(g.data(), n),
                                       s.shock);
  const double h_inv3 = h_inv * h_inv * h_inv;
  s.y *= h_inv3, s.ytilde *= h_inv3, s.rho *= h_inv3, s.y_rate *= h_inv3;
  finish_velocity_terms<Shock>(h_inv3 * h_inv, s);
  return s;
}

// Cullen & Dehnen (2010) eq. 14 and 16: alpha_i = max(alpha_i, alpha_loc,i). The signal velocity
// is c_i + max_j max(-w_ij, 0): CD10 eq. 15 with c_i for the pair mean (this loop writes c_j).
inline void raise_alpha(Particles& p, std::uint32_t i, const DensitySums& s,
                        const HydroConfig& cfg) {
  const ViscosityConfig& v = cfg.viscosity;
  const double c = p.sound_speed[i], h = p.h[i];
  VelocityGradient grad_v = s.shock.grad_v;
  for (double& g : grad_v) g /= s.rho;
  const double xi = v.balsara ? balsara_factor(p.div_v[i], p.curl_v[i], c, h) : 1.0;
  const double alpha_loc = cullen_dehnen_alpha_loc(
      v.alpha, h, c + s.shock.approach, divergence_rate(s.shock.div_a / s.rho, grad_v), xi);
  p.alpha[i] = std::max(p.alpha[i], alpha_loc);
}

template <class Form>
void store_density(Particles& p, std::uint32_t i, const DensitySums& s,
                   const SmoothingLengthSearch& search, const HydroConfig& cfg) {
  p.h[i] = search.h;
  p.num_ngb[i] = search.n;
  p.y[i] = s.y, p.ytilde[i] = s.ytilde, p.density[i] = s.rho;
  p.y_rate[i] = Form::volume::weight_rate_factor(cfg.gas().gamma) * s.y_rate;
  // a_i = [(h/3 ytilde) dy/dh] / [1 + (h/3 ytilde) dytilde/dh] (docs/equations.md), in sum form.
  p.gradh[i] = cfg.grad_h_terms && s.dytilde_q != 0.0 ? s.dy / s.dytilde_q : 0.0;
  Form::set_pressure(p, i, cfg.gas());
  p.div_v[i] = s.div / s.rho;
  p.curl_v[i] = std::hypot(s.curl[0], s.curl[1], s.curl[2]) / s.rho;
}

struct HFailure {
  std::uint32_t index;
  SmoothingLengthSearch search;
};

inline RunError h_failure_error(const Particles& p, const HFailure& f, const HydroConfig& cfg) {
  const std::uint32_t i = f.index;
  return RunError(fmt::format(
      "smoothing length of particle ID {} at ({:.9g}, {:.9g}, {:.9g}) did not converge after {} "
      "iterations: N(h = {:.9g}) = {:.9g}, DesNumNgb {} +- {:g}, last bracket [{:.9g}, {:.9g}]",
      p.id[i], p.pos[0][i], p.pos[1][i], p.pos[2][i], f.search.iterations, f.search.h,
      f.search.n, cfg.num_ngb, cfg.max_ngb_deviation, f.search.lo, f.search.hi));
}

// A kernel support of half a periodic side or more would need two images of one neighbour; the
// minimum-image search keeps one, so that state is a RunError naming the particle (the lowest ID).
inline void check_h_fits_box(const Particles& p, const Box& box,
                             std::span<const std::uint32_t> active) {
  if (!box.periodic) return;
  const double half_side = 0.5 * std::min({box.size[0], box.size[1], box.size[2]});
  std::optional<std::uint32_t> worst;
  for (const std::uint32_t i : active)
    if (p.h[i] >= half_side && (!worst || p.id[i] < p.id[*worst])) worst = i;
  if (!worst) return;
  const std::uint32_t i = *worst;
  throw RunError(fmt::format(
      "smoothing length {:.9g} of particle ID {} at ({:.9g}, {:.9g}, {:.9g}) reaches half the "
      "shortest periodic box side ({:.9g}): the minimum-image neighbour search would miss "
      "neighbours; use a smaller DesNumNgb, more particles or a larger box",
      p.h[i], p.id[i], p.pos[0][i], p.pos[1][i], p.pos[2][i], half_side));
}

// The first search radius of particle i (0 for an h that fails at once).
inline double first_reach(const Particles& p, std::uint32_t i) {
  return std::isfinite(p.h[i]) ? std::max(search_margin * p.h[i], 0.0) : 0.0;
}

// Solves h and stores the density fields of the particles of one chunk of a leaf; a failure is
// kept (the lowest ID) in `failure`. Returns the largest search radius.
template <class Form, class K, bool Shock>
double chunk_density(Particles& p, const Octree& tree, const HydroConfig& cfg,
                     std::span<const std::uint32_t> chunk, const NeighbourBlock& block,
                     NeighbourCandidates& c, std::vector<double>& g,
                     std::optional<HFailure>& failure) {
  double reach = 0.0;
  SmoothingLengthSearch s{.h = 0.0};
  for (const std::uint32_t i : chunk) {
    const HStatus status = solve_h<Form, K>(tree, p, i, cfg, block, c, s);
    reach = std::max(reach, c.radius);
    if (status != HStatus::converged) {
#pragma omp critical(psph_density_failure)
      if (!failure || p.id[i] < p.id[failure->index]) failure = HFailure{i, s};
      continue;
    }
    const DensitySums sums = kernel_sums<Form, K, Shock>(p, i, c, s.h, g);
    store_density<Form>(p, i, sums, s, cfg);
    if constexpr (Shock) raise_alpha(p, i, sums, cfg);
  }
  return reach;
}

// The density loop over `active` (OpenMP over the leaves that hold them, leaf_groups.hpp), with
// (Shock) or without the Cullen & Dehnen (2010) shock indicator; throws RunError if some h fails.
// Returns the largest radius of any neighbour search it made (the reach a halo must cover).
template <class Form, class K, bool Shock>
double run_density_loop(Particles& p, const Octree& tree, const HydroConfig& cfg,
                        std::span<const std::uint32_t> active) {
  compute_weights<Form>(p, cfg.gas().gamma, active);
  const LeafGroups groups = group_by_leaf(tree, active);
  std::optional<HFailure> failure;
  double reach = 0.0;
  const auto n = static_cast<std::int64_t>(groups.size());
#pragma omp parallel if (std::ssize(active) >= min_parallel_neighbour_loop) reduction(max : reach)
  {
    LeafScratch scratch;
    NeighbourCandidates c;
    std::vector<double> gradient_weights;
    const auto reach_of = [&p](std::uint32_t i) { return first_reach(p, i); };
    const auto body = [&](std::span<const std::uint32_t> chunk, const NeighbourBlock& block) {
      reach = std::max(reach, chunk_density<Form, K, Shock>(p, tree, cfg, chunk, block, c,
                                                            gradient_weights, failure));
    };
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t g = 0; g < n; ++g)
      for_each_leaf_chunk<false>(tree, p.pos, groups.leaf[g], groups.of(g), reach_of, scratch, body);
  }
  if (failure) throw h_failure_error(p, *failure, cfg);
  check_h_fits_box(p, tree.box(), active);
  return reach;
}

}  // namespace density_detail

// The density loop over the active particles; throws RunError if some h fails. The viscosity
// scheme is chosen here, once: only cullen-dehnen pays for the shock indicator. Returns the
// largest radius of any neighbour search it made.
template <class Form, class K>
double density_loop(Particles& p, const Octree& tree, const HydroConfig& cfg,
                    std::span<const std::uint32_t> active) {
  if (cfg.viscosity.scheme == ViscosityScheme::cullen_dehnen)
    return density_detail::run_density_loop<Form, K, true>(p, tree, cfg, active);
  return density_detail::run_density_loop<Form, K, false>(p, tree, cfg, active);
}

}  // namespace psph
