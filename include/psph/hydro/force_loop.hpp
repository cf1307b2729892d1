#pragma once
// The force loop, one template for every formulation and kernel: for each active particle, the
// pair terms of pair_terms.hpp over every neighbour j with r_ij < max(h_i, h_j). Writes acc,
// dthermal_dt (the rate of the kicked variable: du/dt, dA/dt, or d(A^(1/gamma))/dt for
// pressure-entropy; 0 for isothermal gas), heat_removed and vsig_max. Needs the
// density-loop fields of all neighbours.
// With ArtCondScheme price08 also the artificial conduction, a template parameter of the pair
// loop (the choice is made once per force loop, never per pair).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "psph/core/particles.hpp"
#include "psph/core/vec3.hpp"
#include "psph/core/vector_clones.hpp"
#include "psph/hydro/formulation.hpp"
#include "psph/hydro/pair_terms.hpp"
#include "psph/hydro/parallel_threshold.hpp"
#include "psph/hydro/viscosity_switch.hpp"
#include "psph/kernels/kernel.hpp"
#include "psph/tree/kept_neighbourhoods.hpp"
#include "psph/tree/neighbour_block.hpp"
#include "psph/tree/octree.hpp"
#include "psph/tree/symmetric_neighbourhoods.hpp"

namespace psph {

// What a pair term reads of one particle, packed so that a neighbour costs two cache lines.
struct alignas(64) ForceInput {
  double vx, vy, vz;        // predicted velocity
  double h_inv;
  double mass;
  double x, xtilde;         // volume weight x and smoothing-length weight xtilde
  double q;                 // x P / y^2
  double a;                 // grad-h factor a (0 with GradHTerms off)
  double pressure, rho, c;  // rho: kernel mass density (viscosity, Morris 1996)
  double alpha, balsara;    // viscosity coefficient, Balsara factor (1 with the switch off)
  double g;                 // heating weight (Formulation::heating_weight; 0 if none)
  double u;                 // specific internal energy P dV / ((gamma - 1) m) (conduction; else 0)
};

// Sums over the neighbours of one particle.
struct ForceSums {
  double fx = 0.0, fy = 0.0, fz = 0.0;  // m_i dv_i/dt
  double du_adiabatic = 0.0;            // m_i du_i/dt from the EOM (u formulations)
  double du_dissipative = 0.0;          // m_i du_i/dt from viscosity and conduction
  double vsig_max = 0.0;
  double heat_sum = 0.0;  // sum_j g_j W_ij(h_j), j = i included (HeatingState::neighbour_sum)
};

namespace force_detail {

template <class Form>
ForceInput force_input(const Particles& p, std::uint32_t i, const HydroConfig& cfg,
                       const GasLaw& gas) {
  const ViscosityConfig& v = cfg.viscosity;
  const double x = p.weight[i];
  return ForceInput{
      .vx = p.vel_pred[0][i], .vy = p.vel_pred[1][i], .vz = p.vel_pred[2][i],
      .h_inv = 1.0 / p.h[i], .mass = p.mass[i],
      .x = x, .xtilde = Form::h_weight::tilde(x),
      .q = x * p.pressure[i] / (p.y[i] * p.y[i]),
      .a = p.gradh[i],
      .pressure = p.pressure[i], .rho = p.density[i], .c = p.sound_speed[i],
      .alpha = v.scheme == ViscosityScheme::constant ? v.alpha : p.alpha[i],
      .balsara = pair_shear_limiter(v, p.div_v[i], p.curl_v[i], p.sound_speed[i], p.h[i]),
      .g = Form::heating_weight(x, p.y[i], p.gradh[i], gas.gamma),
      .u = cfg.conduction.scheme == ConductionScheme::price08  // read only by conduction
               ? Form::internal_energy(gas, p.pressure[i], p.mass[i], x, p.y[i])
               : 0.0};
}

// The inputs of the particles the pair terms read. With many particles active every input is
// computed first; with fewer than a quarter active each is computed on first use instead, so that
// a step with few active particles pays for the inputs it reads, not for N of them (checking
// readiness costs an atomic load per pair: 3% of an all-active Sod step, measured). state[j]: 0
// not yet, 1 being written by some thread, 2 ready; a thread that finds 1 waits for the writer.
template <class Form>
class LazyInputs {
 public:
  LazyInputs(const Particles& p, const HydroConfig& cfg, std::size_t active,
             std::vector<ForceInput>& inputs, std::vector<std::uint8_t>& state)
      : p_(p), cfg_(cfg), gas_(cfg.gas()), inputs_(inputs), state_(state),
        all_ready_(4 * active >= p.size()) {
    inputs_.resize(p.size());
    if (!all_ready_) {
      state_.assign(p.size(), 0);
      return;
    }
    const auto n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static) if (n >= min_parallel_particles)
    for (std::int64_t i = 0; i < n; ++i) inputs_[i] = force_input<Form>(p_, i, cfg_, gas_);
  }
  // Makes the inputs of every particle of `list` ready.
  void ensure(const NeighbourList& list) const {
    if (all_ready_) return;
    for (std::size_t m = 0; m < list.size(); ++m) ensure(list.index[m]);
  }
  std::span<const ForceInput> inputs() const { return inputs_; }

 private:
  void ensure(std::uint32_t j) const {
    std::atomic_ref<std::uint8_t> s(state_[j]);
    if (s.load(std::memory_order_acquire) == 2) return;
    std::uint8_t expected = 0;
    if (s.compare_exchange_strong(expected, 1, std::memory_order_acq_rel)) {
      inputs_[j] = force_input<Form>(p_, j, cfg_, gas_);
      s.store(2, std::memory_order_release);
      return;
    }
    while (s.load(std::memory_order_acquire) != 2) {
    }
  }

  const Particles& p_;
  const HydroConfig& cfg_;
  GasLaw gas_;
  std::vector<ForceInput>& inputs_;
  std::vector<std::uint8_t>& state_;
  bool all_ready_;
};

// What the pair (a = i, b = j) adds to the sums of i: -total d to the force, to du/dt and the
// signal velocity; d = r_i - r_j, r2 = |d|^2 > 0. alpha_u: the conduction coefficient (read
// only with Conduct). Branch-free, so that a loop over the neighbours vectorises.
struct PairTerms {
  double total, du_adiabatic, du_dissipative, v_sig, heat;
};

template <class Form, class K, bool Conduct>
inline PairTerms pair_terms(const ForceInput& a, const ForceInput& b, const Vec3& d, double r2,
                            double alpha_u) {
  const double r = std::sqrt(r2), r_inv = 1.0 / r;
  const double dw_a = kernel_dw_dr<K>(r, a.h_inv) * r_inv;
  const double dw_b = kernel_dw_dr<K>(r, b.h_inv) * r_inv;
  const double vdx = (a.vx - b.vx) * d.x + (a.vy - b.vy) * d.y + (a.vz - b.vz) * d.z;
  const double w = vdx * r_inv;
  const double v_sig = signal_velocity(a.c, b.c, w);
  const double pi = viscosity_pi(viscosity_alpha_ij(a.alpha, b.alpha, a.balsara, b.balsara), v_sig,
                                 w, a.rho, b.rho);
  const double visc = viscosity_pair(a.mass, b.mass, pi, dw_a, dw_b);
  double pressure_term, half_a = 0.0;
  if constexpr (Form::gradient == PressureGradient::lagrangian) {
    half_a = eom_half(a.q, a.a, b.x, b.xtilde, dw_a);
    pressure_term = half_a + eom_half(b.q, b.a, a.x, a.xtilde, dw_b);
  } else {
    pressure_term = morris96_pair(a.mass, b.mass, a.pressure, b.pressure, a.rho, b.rho, dw_a, dw_b);
  }
  PairTerms t{pressure_term + visc, half_a * vdx, 0.5 * visc * vdx, v_sig, 0.0};
  if constexpr (Conduct)
    t.du_dissipative += conduction_pair(a.mass, b.mass, alpha_u, a.pressure, b.pressure, a.rho,
                                        b.rho, a.u, b.u, dw_a, dw_b, r);
  if constexpr (Form::volume::heating_needs_neighbour_sum) t.heat = b.g * kernel_w<K>(r, b.h_inv);
  return t;
}

// The sums of particle i over its neighbours (`list`: every j with r_ij < max(h_i, h_j), i
// itself included): one vectorised pass over the pairs; the pair with itself (r = 0) is a masked
// lane.
template <class Form, class K, bool Conduct>
PSPH_VECTOR_CLONES
ForceSums particle_sums(std::span<const ForceInput> in, std::uint32_t i, double alpha_u,
                        const NeighbourList& list) {
  const ForceInput& a = in[i];
  const ForceInput* const b = in.data();
  const std::uint32_t* const index = list.index.data();
  const double *const dx = list.dx.data(), *const dy = list.dy.data(), *const dz = list.dz.data();
  const double* const r2 = list.r2.data();
  const std::size_t n = list.size();
  double fx = 0.0, fy = 0.0, fz = 0.0, du_ad = 0.0, du_diss = 0.0;
  double heat = a.g * kernel_w<K>(0.0, a.h_inv);  // the self term of the heating sum
  double vsig = a.c;  // a particle without neighbours still has a sound-crossing time
#pragma omp simd reduction(+ : fx, fy, fz, du_ad, du_diss, heat) reduction(max : vsig)
  for (std::size_t k = 0; k < n; ++k) {
    const bool apart = r2[k] > 0.0;
    const Vec3 d{dx[k], dy[k], dz[k]};
    const PairTerms t = pair_terms<Form, K, Conduct>(a, b[index[k]], d, apart ? r2[k] : 1.0,
                                                     alpha_u);
    const double total = apart ? t.total : 0.0;
    fx -= total * d.x, fy -= total * d.y, fz -= total * d.z;
    du_ad += apart ? t.du_adiabatic : 0.0;
    du_diss += apart ? t.du_dissipative : 0.0;
    heat += apart ? t.heat : 0.0;
    vsig = std::max(vsig, apart ? t.v_sig : 0.0);
  }
  return ForceSums{.fx = fx, .fy = fy, .fz = fz, .du_adiabatic = du_ad, .du_dissipative = du_diss,
                   .vsig_max = vsig, .heat_sum = heat};
}

template <class Form>
void store_forces(Particles& p, std::uint32_t i, const ForceSums& s, const GasLaw& gas) {
  const double m_inv = 1.0 / p.mass[i];
  p.acc[0][i] = s.fx * m_inv, p.acc[1][i] = s.fy * m_inv, p.acc[2][i] = s.fz * m_inv;
  p.vsig_max[i] = s.vsig_max;
  if (gas.isothermal()) {
    // A = c_s^2 stays; the heat bath takes the dissipative heating (gas_law.hpp), which the kicks
    // log as the energy that leaves.
    p.heat_removed[i] = s.du_dissipative * m_inv;
    p.dthermal_dt[i] = 0.0;
    return;
  }
  if constexpr (Form::evolves == ThermalVariable::energy) {
    p.dthermal_dt[i] = (s.du_adiabatic + s.du_dissipative) * m_inv;  // docs/equations.md eq. (3)
  } else {
    // m_i du_i = (dE_th/dk_i) dk_i: viscous and conductive heating into the kicked variable k
    // (A, or A^(1/gamma) for pressure-entropy), conserving energy (formulation.hpp).
    const HeatingState k{.m = p.mass[i], .x = p.weight[i], .y = p.y[i],
                         .a = p.gradh[i], .neighbour_sum = s.heat_sum, .gamma = gas.gamma};
    p.dthermal_dt[i] = s.du_dissipative / Form::energy_per_kicked_unit(k);
  }
}

// Each active particle's sums over its symmetric neighbourhood (symmetric_neighbourhoods.hpp:
// OpenMP over the leaves that hold active particles, one gather per leaf out to the largest h of
// its active particles, narrowed per chunk).
template <class Form, class K, bool Conduct>
void run_force_loop(Particles& p, const Octree& tree, const HydroConfig& cfg,
                    std::span<const std::uint32_t> active, const LazyInputs<Form>& inputs,
                    KeptNeighbourhoods* keep) {
  const double alpha_u = cfg.conduction.alpha;
  const GasLaw gas = cfg.gas();
  for_each_symmetric_neighbourhood(tree, p, active, [&](std::uint32_t i, const NeighbourList& n) {
    inputs.ensure(n);  // i itself is in n (r = 0)
    store_forces<Form>(p, i, particle_sums<Form, K, Conduct>(inputs.inputs(), i, alpha_u, n),
                       gas);
    if (keep && keep->wanted(i)) keep->record(i, n);
  });
}

}  // namespace force_detail

// The force loop over the active particles (OpenMP). `inputs` and `state` are scratch storage,
// reused; the neighbourhoods `keep` wants (if not null) are kept in it for the timestep limiter.
// The conduction scheme is chosen here, once: only price08 pays for the conduction term.
template <class Form, class K>
void force_loop(Particles& p, const Octree& tree, const HydroConfig& cfg,
                std::span<const std::uint32_t> active, std::vector<ForceInput>& inputs,
                std::vector<std::uint8_t>& state, KeptNeighbourhoods* keep = nullptr) {
  using namespace force_detail;
  const LazyInputs<Form> lazy(p, cfg, active.size(), inputs, state);
  if (cfg.conduction.scheme == ConductionScheme::price08)
    run_force_loop<Form, K, true>(p, tree, cfg, active, lazy, keep);
  else
    run_force_loop<Form, K, false>(p, tree, cfg, active, lazy, keep);
}

}  // namespace psph
