// The prediction of a particle's state between its kicks (hydro/state_prediction.hpp) against the
// state itself: a disordered gas in a smooth compressive flow with a smooth heating rate is
// drifted by dt, and its predicted h, y, rho and P are compared with a density loop on the drifted
// positions and predicted thermal variables, and with the values before the drift (no
// prediction). The prediction is Euler's step from the rates of the last density loop: div v at
// fixed h, as GADGET-2 takes it, and y_rate. What it leaves out is first order too: the kernel
// sums' dependence on h as h follows the flow (the grad-h factor a, up to 0.5 and 0.11 on average
// on this set) and, for the x-weighted sums, the difference between the mass-weighted div v and
// their own rate. Measured here: the prediction leaves 11-31% of the change
// (docs/performance.md). The test asserts what that argument bounds: the error is first order,
// and at most half of what no prediction leaves; a sign error, a missing factor or an unpredicted
// field fails it (checked: h grown by exp(-div v dt / 3), or y not compressed, fails it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "test_hydro_fixtures.hpp"

namespace psph::test {
namespace {

constexpr double two_pi = 2.0 * constants::pi;

// The largest relative differences of h, y, rho and P between two states of the same particles.
struct StateDifference {
  double h = 0.0, y = 0.0, rho = 0.0, pressure = 0.0;
};

StateDifference difference(const Particles& a, const Particles& exact) {
  StateDifference d;
  const auto relative = [](double u, double v) { return std::abs(u - v) / std::abs(v); };
  for (std::size_t i = 0; i < exact.size(); ++i) {
    d.h = std::max(d.h, relative(a.h[i], exact.h[i]));
    d.y = std::max(d.y, relative(a.y[i], exact.y[i]));
    d.rho = std::max(d.rho, relative(a.density[i], exact.density[i]));
    d.pressure = std::max(d.pressure, relative(a.pressure[i], exact.pressure[i]));
  }
  return d;
}

// After a drift of dt: the predicted state's and the unpredicted one's differences from the
// density loop at the drifted state.
struct Errors {
  StateDifference predicted, unpredicted;
};

class HydroStatePrediction : public testing::TestWithParam<Scheme> {
 protected:
  void SetUp() override {
    cfg_ = inviscid(config_for(GetParam()));
    solver_ = make_hydro_solver(cfg_);
    std::mt19937_64 rng(11);
    p0_ = stretched_lattice(10, 0.2, 0.2, rng);
    vary_masses_and_thermal(p0_, rng);
    guess_h(p0_, 1.0, cfg_.num_ngb);
    start_state(p0_, cfg_);
    for (std::size_t i = 0; i < p0_.size(); ++i) {
      const double x = p0_.pos[0][i], y = p0_.pos[1][i], z = p0_.pos[2][i];
      // div v = 2 pi V (cos 2 pi x + 0.7 cos 2 pi y + 0.4 cos 2 pi z): |div v| dt <= 0.02
      p0_.vel[0][i] = velocity * (std::sin(two_pi * x) + 0.5 * std::sin(two_pi * y));
      p0_.vel[1][i] = velocity * 0.7 * std::sin(two_pi * y);
      p0_.vel[2][i] = velocity * 0.4 * std::sin(two_pi * z);
      p0_.dthermal_dt[i] = heating * p0_.thermal_pred[i] * (1.0 + 0.5 * std::cos(two_pi * z));
    }
    p0_.vel_pred = p0_.vel;
    density(p0_);
  }

  void density(Particles& p) const {
    Octree tree;
    tree.build(p.pos, p.h, p.mass, box_);
    solver_->density(p, tree, box_, all_indices(p));
  }

  Errors errors_after(double dt) const {
    Particles predicted = p0_;
    drift(predicted, dt, box_);
    EXPECT_EQ(solver_->predict(predicted, dt), predicted.size());
    Particles exact = predicted;
    density(exact);
    return {difference(predicted, exact), difference(p0_, exact)};
  }

  static constexpr double velocity = 0.1;
  static constexpr double heating = 1.0;  // the kicked variable grows by 3-5% over dt = 0.03
  HydroConfig cfg_;
  std::unique_ptr<HydroSolver> solver_;
  Particles p0_;
  Box box_{{1.0, 1.0, 1.0}, true};
};

void expect_predicted(const char* field, double coarse, double fine, double unpredicted) {
  EXPECT_GT(coarse / fine, 1.7) << field << ": not first order";
  EXPECT_LT(coarse, 0.5 * unpredicted) << field << ": the prediction misses the change";
}

TEST_P(HydroStatePrediction, CapturesTheChangeOfTheStateToFirstOrder) {
  const double dt = 0.03;
  const Errors coarse = errors_after(dt), fine = errors_after(0.5 * dt);
  const StateDifference& c = coarse.predicted;
  const StateDifference& f = fine.predicted;
  const StateDifference& u = coarse.unpredicted;
  std::printf("[ predict  ] %s, dt %.3g: h %.2e y %.2e rho %.2e P %.2e (unpredicted %.2e %.2e "
              "%.2e %.2e); dt/2: %.2e %.2e %.2e %.2e\n", GetParam().name.c_str(), dt, c.h, c.y,
              c.rho, c.pressure, u.h, u.y, u.rho, u.pressure, f.h, f.y, f.rho, f.pressure);
  expect_predicted("h", c.h, f.h, u.h);
  expect_predicted("y", c.y, f.y, u.y);
  expect_predicted("rho", c.rho, f.rho, u.rho);
  expect_predicted("P", c.pressure, f.pressure, u.pressure);
}

INSTANTIATE_TEST_SUITE_P(SixSchemes, HydroStatePrediction, testing::ValuesIn(exact_schemes()),
                         scheme_name);

}  // namespace
}  // namespace psph::test
