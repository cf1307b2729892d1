#include "psph/hydro/anderson_mixing.hpp"

#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_vector.h>

#include <memory>
#include <utility>

namespace psph {

AndersonMixing::AndersonMixing(std::size_t memory,
                               std::function<void(std::span<double>)> global_sum)
    : memory_(memory), global_sum_(std::move(global_sum)) {}

// gamma from the normal equations (dF^T dF + eps I) gamma = dF^T f (global dot products), with a
// relative Tikhonov term eps = 1e-12 tr(dF^T dF) against nearly parallel columns; solved by SVD,
// which (unlike Cholesky) cannot fail on a numerically singular matrix.
std::vector<double> AndersonMixing::least_squares(std::span<const double> f) const {
  const std::size_t m = df_.size();
  std::vector<double> gamma(m, 0.0);
  if (m == 0) return gamma;
  std::vector<double> sums(m * m + m, 0.0);  // the matrix (lower triangle), then the rhs
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t i = 0; i < f.size(); ++i) {
      for (std::size_t b = 0; b <= a; ++b) sums[a * m + b] += df_[a][i] * df_[b][i];
      sums[m * m + a] += df_[a][i] * f[i];
    }
  if (global_sum_) global_sum_(sums);
  double trace = 0.0;
  for (std::size_t a = 0; a < m; ++a) trace += sums[a * m + a];
  if (!(trace > 0.0)) return gamma;
  using Matrix = std::unique_ptr<gsl_matrix, decltype(&gsl_matrix_free)>;
  using Vector = std::unique_ptr<gsl_vector, decltype(&gsl_vector_free)>;
  const Matrix u(gsl_matrix_alloc(m, m), gsl_matrix_free);
  const Matrix v(gsl_matrix_alloc(m, m), gsl_matrix_free);
  const Vector s(gsl_vector_alloc(m), gsl_vector_free), work(gsl_vector_alloc(m), gsl_vector_free);
  const Vector rhs(gsl_vector_alloc(m), gsl_vector_free);
  for (std::size_t a = 0; a < m; ++a) {
    for (std::size_t b = 0; b <= a; ++b) {
      gsl_matrix_set(u.get(), a, b, sums[a * m + b]);
      gsl_matrix_set(u.get(), b, a, sums[a * m + b]);
    }
    gsl_matrix_set(u.get(), a, a, sums[a * m + a] + 1e-12 * trace);
    gsl_vector_set(rhs.get(), a, sums[m * m + a]);
  }
  gsl_linalg_SV_decomp(u.get(), v.get(), s.get(), work.get());
  gsl_vector_view g = gsl_vector_view_array(gamma.data(), m);
  gsl_linalg_SV_solve(u.get(), v.get(), s.get(), rhs.get(), &g.vector);
  return gamma;
}

void AndersonMixing::step(std::span<double> z, std::span<const double> f) {
  if (!z_prev_.empty()) {
    std::vector<double> dz(z.size()), df(z.size());
    for (std::size_t i = 0; i < z.size(); ++i) dz[i] = z[i] - z_prev_[i], df[i] = f[i] - f_prev_[i];
    dz_.push_back(std::move(dz)), df_.push_back(std::move(df));
    if (dz_.size() > memory_) dz_.pop_front(), df_.pop_front();
  }
  z_prev_.assign(z.begin(), z.end());
  f_prev_.assign(f.begin(), f.end());
  const std::vector<double> gamma = least_squares(f);
  for (std::size_t i = 0; i < z.size(); ++i) {
    double correction = 0.0;
    for (std::size_t a = 0; a < gamma.size(); ++a) correction += gamma[a] * (dz_[a][i] + df_[a][i]);
    z[i] += f[i] - correction;
  }
}

}  // namespace psph
