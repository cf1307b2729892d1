#include "psph/turbulence/ou_process.hpp"

#include <gsl/gsl_randist.h>

#include <cmath>
#include <cstring>
#include <new>
#include <stdexcept>

namespace psph {

OrnsteinUhlenbeck::OrnsteinUhlenbeck(std::size_t count, double sigma, double correlation_time,
                                     std::uint64_t seed)
    : sigma_(sigma), correlation_time_(correlation_time), values_(count),
      rng_(gsl_rng_alloc(gsl_rng_mt19937)) {
  if (!rng_) throw std::bad_alloc();
  gsl_rng_set(rng_.get(), static_cast<unsigned long>(seed));
  for (double& x : values_) x = sigma_ * gsl_ran_ugaussian(rng_.get());
}

void OrnsteinUhlenbeck::advance(double dt) {
  const double f = std::exp(-dt / correlation_time_);
  const double kick = sigma_ * std::sqrt(1.0 - f * f);
  for (double& x : values_) x = f * x + kick * gsl_ran_ugaussian(rng_.get());
}

std::vector<std::byte> OrnsteinUhlenbeck::state() const {
  const std::size_t value_bytes = values_.size() * sizeof(double);
  const std::size_t rng_bytes = gsl_rng_size(rng_.get());
  std::vector<std::byte> out(value_bytes + rng_bytes);
  std::memcpy(out.data(), values_.data(), value_bytes);
  std::memcpy(out.data() + value_bytes, gsl_rng_state(rng_.get()), rng_bytes);
  return out;
}

void OrnsteinUhlenbeck::restore(std::span<const std::byte> saved) {
  const std::size_t value_bytes = values_.size() * sizeof(double);
  const std::size_t rng_bytes = gsl_rng_size(rng_.get());
  if (saved.size() != value_bytes + rng_bytes)
    throw std::invalid_argument("OU state of " + std::to_string(saved.size()) + " bytes, expected " +
                                std::to_string(value_bytes + rng_bytes));
  std::memcpy(values_.data(), saved.data(), value_bytes);
  std::memcpy(gsl_rng_state(rng_.get()), saved.data() + value_bytes, rng_bytes);
}

}  // namespace psph
