#pragma once
// A vector of independent Ornstein-Uhlenbeck processes with variance sigma^2 and correlation
// time T (Uhlenbeck & Ornstein 1930; as the forcing of Eswaran & Pope 1988, Comput. Fluids 16,
// 257), advanced with the exact update over a step dt,
//   x(t + dt) = f x(t) + sigma sqrt(1 - f^2) xi,   f = exp(-dt / T),  xi ~ N(0, 1),
// so that <x^2> = sigma^2 and <x(t) x(t + tau)> = sigma^2 exp(-|tau| / T) for any dt. The start
// is a draw from that stationary distribution. The random numbers come from GSL's MT19937 with
// a seed; the state (values and generator) can be saved and restored bit for bit.
#include <gsl/gsl_rng.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace psph {

class OrnsteinUhlenbeck {
 public:
  OrnsteinUhlenbeck(std::size_t count, double sigma, double correlation_time, std::uint64_t seed);

  void advance(double dt);
  std::span<const double> values() const { return values_; }
  double sigma() const { return sigma_; }

  // The whole state: the values, then the generator's bytes.
  std::vector<std::byte> state() const;
  // Takes back a state() of a process of the same count; throws std::invalid_argument otherwise.
  void restore(std::span<const std::byte> saved);

 private:
  struct FreeRng {
    void operator()(gsl_rng* r) const { gsl_rng_free(r); }
  };
  double sigma_, correlation_time_;
  std::vector<double> values_;
  std::unique_ptr<gsl_rng, FreeRng> rng_;
};

}  // namespace psph
