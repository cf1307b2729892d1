#pragma once
// Anderson (1965) acceleration of a fixed-point iteration z <- g(z), in the "type II" form of
// Walker & Ni (2011, SIAM J. Numer. Anal. 49, 1715, eq. 2.2 with beta = 1): with the residual
// f_k = g(z_k) - z_k and the last m differences dZ, dF of iterates and residuals,
//   gamma = argmin |f_k - dF gamma|,   z_{k+1} = z_k + f_k - (dZ + dF) gamma.
// Vectors are this rank's part; dot products go through global_sum (MPI: a sum over ranks).
#include <cstddef>
#include <deque>
#include <functional>
#include <span>
#include <vector>

namespace psph {

class AndersonMixing {
 public:
  // global_sum(v) replaces v by its sum over ranks (left empty: a single rank).
  AndersonMixing(std::size_t memory, std::function<void(std::span<double>)> global_sum = {});

  // Given the current iterate z and its residual f = g(z) - z, overwrites z with the next one.
  void step(std::span<double> z, std::span<const double> f);

 private:
  std::vector<double> least_squares(std::span<const double> f) const;

  std::size_t memory_;
  std::function<void(std::span<double>)> global_sum_;
  std::vector<double> z_prev_, f_prev_;
  std::deque<std::vector<double>> dz_, df_;  // newest last
};

}  // namespace psph
