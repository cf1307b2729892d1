#include "psph/hydro/hydro_solver.hpp"

#include <stdexcept>
#include <type_traits>
#include <vector>

#include "psph/hydro/density_loop.hpp"
#include "psph/hydro/force_loop.hpp"
#include "psph/hydro/formulation.hpp"
#include "psph/hydro/state_prediction.hpp"

namespace psph {
namespace {

template <class Form, class K>
class HydroSolverImpl final : public HydroSolver {
 public:
  explicit HydroSolverImpl(const HydroConfig& cfg) : cfg_(cfg) {}

  double density(Particles& p, const Octree& tree, const Box& /*box*/,
                 std::span<const std::uint32_t> active) override {
    return density_loop<Form, K>(p, tree, cfg_, active);
  }
  void forces(Particles& p, const Octree& tree, const Box& /*box*/,
              std::span<const std::uint32_t> active, KeptNeighbourhoods* keep) override {
    force_loop<Form, K>(p, tree, cfg_, active, inputs_, input_state_, keep);
  }
  std::size_t predict(Particles& p, double dt) override { return predict_state<Form>(p, dt, cfg_); }
  void express_kicked(Particles& p, std::span<const std::uint32_t> which) override {
    express_kicked_state<Form>(p, which, cfg_);
  }
  void update_weights(Particles& p, std::span<const std::uint32_t> which) override {
    compute_weights<Form>(p, cfg_.gas().gamma, which);
  }

 private:
  HydroConfig cfg_;
  std::vector<ForceInput> inputs_;          // scratch of the force loop
  std::vector<std::uint8_t> input_state_;  // which of inputs_ are ready (force_loop.hpp)
};

template <class Volume, PressureGradient G, class K>
std::unique_ptr<HydroSolver> with_h_weight(const HydroConfig& cfg) {
  if (cfg.h_weight == SmoothingLengthWeight::same)
    return std::make_unique<HydroSolverImpl<Formulation<Volume, SameWeight, G>, K>>(cfg);
  return std::make_unique<HydroSolverImpl<Formulation<Volume, NumberWeight, G>, K>>(cfg);
}

// The Morris (1996) gradient exists for the density-entropy volume only.
template <class Volume, class K>
std::unique_ptr<HydroSolver> with_gradient(const HydroConfig& cfg) {
  if constexpr (std::is_same_v<Volume, DensityVolume>)
    if (cfg.pressure_gradient == PressureGradient::morris96)
      return with_h_weight<Volume, PressureGradient::morris96, K>(cfg);
  if (cfg.pressure_gradient != PressureGradient::lagrangian)
    throw std::invalid_argument("the Morris (1996) pressure gradient needs the density-entropy "
                                "volume");
  return with_h_weight<Volume, PressureGradient::lagrangian, K>(cfg);
}

template <class K>
std::unique_ptr<HydroSolver> for_kernel(const HydroConfig& cfg) {
  return dispatch_volume(cfg.formulation, [&](auto volume) {
    return with_gradient<typename decltype(volume)::type, K>(cfg);
  });
}

}  // namespace

std::unique_ptr<HydroSolver> make_hydro_solver(const HydroConfig& cfg) {
  check_equation_of_state(cfg);
  return dispatch_kernel(cfg.kernel,
                         [&](auto kernel) { return for_kernel<decltype(kernel)>(cfg); });
}

}  // namespace psph
