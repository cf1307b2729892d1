// Turbulence driving (turbulence/): the OU statistics against the analytic stationary variance
// and autocorrelation exp(-tau / T), with tolerances of 5 standard errors of the estimators for
// the sample size; the projection (solenoidal: div a = 0 to roundoff; compressive: curl a = 0);
// the rms of the field; a restored state continuing bit for bit; the work of a kick.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "psph/turbulence/driving_modes.hpp"
#include "psph/turbulence/driving_work.hpp"
#include "psph/turbulence/ou_process.hpp"
#include "psph/turbulence/turbulence_driving.hpp"

using namespace psph;

namespace {

DrivingConfig config(double zeta) {
  DrivingConfig c;
  c.acceleration = 0.7;
  c.solenoidal_weight = zeta;
  c.correlation_time = 0.5;
  c.update_time = 0.05;
  c.seed = 1234;
  return c;
}

const Box box{{1.0, 1.0, 1.0}, true};

// Central differences of the driving field: div a and |curl a| at x, step eps. Truncation
// eps^2 k^3 a / 6 (~1e-7 a for k = 6 pi, eps = 1e-5) and roundoff 1e-16 a / eps.
std::array<double, 2> div_and_curl(const TurbulenceDriving& d, std::array<double, 3> x, double eps) {
  double grad[3][3];
  for (int j = 0; j < 3; ++j) {
    std::array<double, 3> lo = x, hi = x;
    lo[j] -= eps;
    hi[j] += eps;
    const auto a = d.acceleration(lo[0], lo[1], lo[2]), b = d.acceleration(hi[0], hi[1], hi[2]);
    for (int i = 0; i < 3; ++i) grad[i][j] = (b[i] - a[i]) / (2 * eps);  // d a_i / d x_j
  }
  const double div = grad[0][0] + grad[1][1] + grad[2][2];
  const double cx = grad[2][1] - grad[1][2], cy = grad[0][2] - grad[2][0], cz = grad[1][0] - grad[0][1];
  return {div, std::sqrt(cx * cx + cy * cy + cz * cz)};
}

// Mean and standard error of a series by batch means (batches much longer than its correlation).
std::array<double, 2> batch_mean(const std::vector<double>& series, std::size_t batches) {
  const std::size_t len = series.size() / batches;
  std::vector<double> means(batches);
  for (std::size_t b = 0; b < batches; ++b)
    means[b] = std::accumulate(series.begin() + b * len, series.begin() + (b + 1) * len, 0.0) / len;
  const double mean = std::accumulate(means.begin(), means.end(), 0.0) / batches;
  double var = 0.0;
  for (const double m : means) var += (m - mean) * (m - mean);
  return {mean, std::sqrt(var / (batches - 1) / batches)};
}

}  // namespace

TEST(DrivenModes, BandHoldsOneOfEachPairWithinItsRadii) {
  const auto modes = driven_modes(1.0, 3.0);
  // Integer vectors with 1 <= |n| <= 3 (counted by brute force), halved by the +-n pairs.
  int count = 0;
  for (int x = -3; x <= 3; ++x)
    for (int y = -3; y <= 3; ++y)
      for (int z = -3; z <= 3; ++z) {
        const int n2 = x * x + y * y + z * z;
        if (n2 >= 1 && n2 <= 9) ++count;
      }
  EXPECT_EQ(2 * modes.size(), static_cast<std::size_t>(count));
  for (const auto& m : modes)
    for (const auto& other : modes)
      EXPECT_FALSE(m[0] == -other[0] && m[1] == -other[1] && m[2] == -other[2]);
}

TEST(OrnsteinUhlenbeck, VarianceMeanAndAutocorrelationMatchTheStationaryProcess) {
  const double sigma = 2.0, T = 1.0, dt = 0.1;
  const std::size_t comps = 64, steps = 20000, lag = 10;  // lag dt = T
  OrnsteinUhlenbeck ou(comps, sigma, T, 99);
  std::vector<double> x(comps * steps);
  for (std::size_t t = 0; t < steps; ++t) {
    std::copy(ou.values().begin(), ou.values().end(), x.begin() + t * comps);
    ou.advance(dt);
  }
  const double f = std::exp(-dt / T), N = double(comps * steps);
  double sum = 0.0, sum2 = 0.0, lagged = 0.0, base = 0.0;
  for (std::size_t t = 0; t < steps; ++t)
    for (std::size_t c = 0; c < comps; ++c) {
      const double v = x[t * comps + c];
      sum += v;
      sum2 += v * v;
      if (t + lag < steps) {
        lagged += v * x[(t + lag) * comps + c];
        base += v * v;
      }
    }
  // Standard errors for an AR(1) series of coefficient f (N samples, components independent):
  // mean sigma sqrt((1 + f) / ((1 - f) N)); mean square sigma^2 sqrt(2 (1 + f^2) / ((1 - f^2) N));
  // lag-L autocorrelation (Bartlett 1946) sqrt(((1 + f^2)(1 - f^2L) / (1 - f^2) - 2 L f^2L) / N).
  const double se_mean = sigma * std::sqrt((1 + f) / ((1 - f) * N));
  const double se_var = sigma * sigma * std::sqrt(2 * (1 + f * f) / ((1 - f * f) * N));
  const double f2L = std::pow(f, 2.0 * lag);
  const double se_rho = std::sqrt(((1 + f * f) * (1 - f2L) / (1 - f * f) - 2.0 * lag * f2L) / N);
  EXPECT_NEAR(sum / N, 0.0, 5 * se_mean);
  EXPECT_NEAR(sum2 / N, sigma * sigma, 5 * se_var);
  EXPECT_NEAR(lagged / base, std::exp(-1.0), 5 * se_rho);
}

TEST(OrnsteinUhlenbeck, RestoredStateContinuesBitForBit) {
  OrnsteinUhlenbeck a(12, 1.0, 0.3, 5);
  for (int i = 0; i < 17; ++i) a.advance(0.01);
  OrnsteinUhlenbeck b(12, 1.0, 0.3, 777);
  b.restore(a.state());
  for (int i = 0; i < 50; ++i) {
    a.advance(0.01);
    b.advance(0.01);
  }
  for (std::size_t k = 0; k < 12; ++k) EXPECT_EQ(a.values()[k], b.values()[k]);
  EXPECT_THROW(OrnsteinUhlenbeck(11, 1.0, 0.3, 5).restore(a.state()), std::invalid_argument);
}

TEST(TurbulenceDriving, SolenoidalFieldHasNoDivergenceAndCompressiveNoCurl) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const double zeta : {1.0, 0.0}) {
    TurbulenceDriving d(config(zeta), box, 0.0);
    d.advance_to(1.3);
    // The amplitudes: k . b = 0 (solenoidal) or k x b = 0 (compressive) to roundoff.
    for (std::size_t m = 0; m < d.mode_count(); ++m) {
      const auto& n = d.modes()[m];
      const auto& b = d.cosine_amplitude(m);
      const double nb = n[0] * b[0] + n[1] * b[1] + n[2] * b[2];
      const double nn = std::sqrt(double(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]));
      const double bb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
      if (zeta == 1.0) {
        EXPECT_LE(std::abs(nb), 1e-15 * nn * bb * 4);
      } else {
        EXPECT_NEAR(std::abs(nb), nn * bb, 1e-15 * nn * bb * 4);
      }
    }
    // The field: the vanishing derivative at the finite-difference floor (~1e-6 k a), the other
    // of order k a_rms (k ~ 2 pi 2).
    const double scale = 4 * M_PI * config(zeta).acceleration;
    for (int trial = 0; trial < 20; ++trial) {
      const auto dc = div_and_curl(d, {u(rng), u(rng), u(rng)}, 1e-5);
      EXPECT_LT(std::abs(zeta == 1.0 ? dc[0] : dc[1]), 1e-6 * scale);
    }
  }
}

TEST(TurbulenceDriving, FieldRmsAndSolenoidalFractionAreAsSet) {
  const double zeta = 0.5;
  TurbulenceDriving d(config(zeta), box, 0.0);
  std::vector<double> square, longitudinal;
  for (int j = 1; j <= 40000; ++j) {
    d.advance_to(j * config(zeta).update_time);
    square.push_back(d.mean_square());
    double par = 0.0;  // the compressive part: (k . b)^2 / k^2, summed like mean_square
    for (std::size_t m = 0; m < d.mode_count(); ++m) {
      const auto& n = d.modes()[m];
      const double nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
      for (const auto& v : {d.cosine_amplitude(m), d.sine_amplitude(m)}) {
        const double nv = n[0] * v[0] + n[1] * v[1] + n[2] * v[2];
        par += 0.5 * nv * nv / nn;
      }
    }
    longitudinal.push_back(par);
  }
  // 40000 updates = 4000 T: 40 batches of 100 T each are independent to exp(-100).
  const auto ms = batch_mean(square, 40), lo = batch_mean(longitudinal, 40);
  const double a = config(zeta).acceleration;
  EXPECT_NEAR(ms[0], a * a, 5 * ms[1]);
  // Compressive share of the power: (1 - zeta)^2 / (2 zeta^2 + (1 - zeta)^2) = 1/3 for zeta 1/2.
  EXPECT_NEAR(lo[0] / ms[0], 1.0 / 3.0, 5 * (lo[1] / ms[0] + ms[1] * lo[0] / (ms[0] * ms[0])));
}

TEST(TurbulenceDriving, FieldIsTheSumOfItsModes) {
  TurbulenceDriving d(config(0.3), Box{{1.0, 2.0, 0.5}, true}, 0.0);
  d.advance_to(0.7);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const std::array<double, 3> x{u(rng), 2 * u(rng), 0.5 * u(rng)};
    std::array<double, 3> direct{};
    double scale = 0.0;
    for (std::size_t m = 0; m < d.mode_count(); ++m) {
      const auto& n = d.modes()[m];
      const double phase = 2 * M_PI * (n[0] * x[0] / 1.0 + n[1] * x[1] / 2.0 + n[2] * x[2] / 0.5);
      for (int a = 0; a < 3; ++a) {
        direct[a] += d.cosine_amplitude(m)[a] * std::cos(phase) + d.sine_amplitude(m)[a] * std::sin(phase);
        scale += std::abs(d.cosine_amplitude(m)[a]) + std::abs(d.sine_amplitude(m)[a]);
      }
    }
    const auto a = d.acceleration(x[0], x[1], x[2]);
    // The phase products accumulate a few ulp per factor (at most 32 factors per axis).
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], direct[k], 1e-14 * scale);
  }
}

TEST(TurbulenceDriving, FieldIsFrozenBetweenUpdatesAndRestoresBitwise) {
  TurbulenceDriving a(config(1.0), box, 0.25);
  a.advance_to(0.25 + 0.049);
  EXPECT_EQ(a.updates(), 0);
  a.advance_to(0.25 + 0.3);
  EXPECT_EQ(a.updates(), 6);
  TurbulenceDriving b(config(1.0), box, 0.25);
  b.restore(a.state());
  a.advance_to(2.0);
  b.advance_to(2.0);
  const auto x = a.acceleration(0.1, 0.2, 0.3), y = b.acceleration(0.1, 0.2, 0.3);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(x[k], y[k]);
  EXPECT_EQ(a.updates(), b.updates());
}

// The driving's share of each kick's kinetic-energy change, and the heat an isothermal gas
// removes over the kick's (recovered) length.
TEST(DrivingWork, IsTheDrivingShareOfTheKineticEnergyChangeOfAKick) {
  Particles p;
  hold_optional_fields(p, {.driving = true, .isothermal = true});
  p.resize(50);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> tau(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.mass[i] = 1.0 + u(rng) * 0.5;
    for (int a = 0; a < 3; ++a) {
      p.vel[a][i] = u(rng);
      p.drive_acc[a][i] = u(rng);
      p.acc[a][i] = p.drive_acc[a][i] + u(rng);  // hydro part + driving part
    }
    tau[i] = 0.01 * (1.0 + u(rng));
    p.heat_removed[i] = 1.0 + u(rng);
  }
  DrivingWork work;
  work.before(p, p.size());
  double expect = 0.0, heat = 0.0, total = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    double drive = 0.0, before = 0.0, after = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double v0 = p.vel[a][i];
      p.vel[a][i] += p.acc[a][i] * tau[i];
      drive += p.drive_acc[a][i] * 0.5 * (v0 + p.vel[a][i]) * tau[i];
      before += v0 * v0;
      after += p.vel[a][i] * p.vel[a][i];
    }
    expect += p.mass[i] * drive;
    heat += p.mass[i] * p.heat_removed[i] * tau[i];
    total += 0.5 * p.mass[i] * (after - before);
  }
  // tau is recovered from velocity differences of size ~1e-2 |v|: ~1e-14 relative.
  const KickEnergy e = work.after(p);
  EXPECT_NEAR(e.driving_work, expect, 1e-12 * std::abs(total));
  EXPECT_NEAR(e.heat_removed, heat, 1e-12 * heat);
}
