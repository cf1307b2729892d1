// SPH kernels: normalisation, derivative consistency, continuity, shape, registry and dispatch.
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "psph/core/constants.hpp"
#include "psph/kernels/kernel.hpp"

namespace psph {
namespace {

// max |d3w/dq3| over the pieces of every kernel here, computed symbolically from their
// definitions: 930 (Wendland C6), next 496 (C4), 418 (M6); 1e3 bounds them all.
constexpr double kMaxD3 = 1.0e3;
// Roundoff of one evaluation: the terms summed are at most ~35 in magnitude for w and ~250 for
// dw/dq (both M6 near q = 0: norm 17.4 times 1 + 6 (2/3)^5 + 15 (1/3)^5, resp. 5 + 30 (2/3)^4 +
// 75 (1/3)^4). With <= 16 roundings of eps/2 each, w is good to 8 eps 35 = 6e-14 and dw/dq to
// 8 eps 250 = 4.4e-13 (measured: <= 4e-15 for both).
constexpr double kRoundoffW = 6.0e-14;
constexpr double kRoundoffDw = 5.0e-13;

// The values the specification fixes for each kernel (name, default neighbour number).
struct Spec {
  KernelType type;
  std::string_view name;
  double num_ngb;
};
constexpr Spec kSpecs[] = {
    {KernelType::cubic_spline, "cubic-spline", 32.0},
    {KernelType::quintic_spline, "quintic-spline", 128.0},
    {KernelType::wendland_c2, "wendland-c2", 100.0},
    {KernelType::wendland_c4, "wendland-c4", 200.0},
    {KernelType::wendland_c6, "wendland-c6", 300.0},
    {KernelType::core_triangle_cubic, "core-triangle-cubic", 32.0},
    {KernelType::core_triangle_quartic, "core-triangle-quartic", 128.0},
};

const Spec& spec_of(KernelType type) {
  return *std::find_if(std::begin(kSpecs), std::end(kSpecs),
                       [type](const Spec& s) { return s.type == type; });
}

template <class K, KernelType T>
struct Case {
  using Kernel = K;
  static constexpr KernelType type = T;
};
using Cases = ::testing::Types<Case<CubicSpline, KernelType::cubic_spline>,
                               Case<QuinticSpline, KernelType::quintic_spline>,
                               Case<WendlandC2, KernelType::wendland_c2>,
                               Case<WendlandC4, KernelType::wendland_c4>,
                               Case<WendlandC6, KernelType::wendland_c6>,
                               Case<CoreTriangleCubic, KernelType::core_triangle_cubic>,
                               Case<CoreTriangleQuartic, KernelType::core_triangle_quartic>>;
struct CaseNames {
  template <class C>
  static std::string GetName(int) {
    std::string s = C::Kernel::name;
    std::replace(s.begin(), s.end(), '-', '_');
    return s;
  }
};

template <class K>
concept HasCore = requires { K::core_radius; };

// 0, the interior knots, 1: the ends of the polynomial pieces.
template <class K>
std::vector<double> piece_edges() {
  std::vector<double> e{0.0};
  e.insert(e.end(), K::knots.begin(), K::knots.end());
  e.push_back(1.0);
  return e;
}

// A dense grid on (0, 1] plus points at and next to every knot and at q = 1.
template <class K>
std::vector<double> sample_points() {
  std::vector<double> qs;
  for (int i = 1; i <= 2000; ++i) qs.push_back(i / 2000.0);
  for (double k : piece_edges<K>())
    for (double d : {0.0, 1e-5, 1e-4, 1e-3}) {
      if (k - d > 0.0) qs.push_back(k - d);
      if (k + d <= 1.0) qs.push_back(k + d);
    }
  return qs;
}

template <class F>
double integrate(F f, double a, double b) {
  gsl_function g{[](double x, void* p) { return (*static_cast<F*>(p))(x); }, &f};
  std::unique_ptr<gsl_integration_workspace, decltype(&gsl_integration_workspace_free)> ws(
      gsl_integration_workspace_alloc(200), &gsl_integration_workspace_free);
  double result = 0.0, abserr = 0.0;
  EXPECT_EQ(gsl_integration_qags(&g, a, b, 1e-15, 1e-13, 200, ws.get(), &result, &abserr),
            GSL_SUCCESS);
  return result;
}

template <class C>
class KernelTest : public ::testing::Test {};
TYPED_TEST_SUITE(KernelTest, Cases, CaseNames);

// 4 pi int_0^1 q^2 w dq = 1. Each piece is a polynomial of degree <= 13, which the 21-point
// Gauss-Kronrod rule integrates exactly, so only roundoff (~1e-15) remains; 1e-10 as specified.
TYPED_TEST(KernelTest, NormalisedOverUnitBall) {
  using K = typename TypeParam::Kernel;
  const auto e = piece_edges<K>();
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < e.size(); ++i)
    total += integrate([](double q) { return 4.0 * constants::pi * q * q * K::w(q); }, e[i],
                       e[i + 1]);
  EXPECT_NEAR(total, 1.0, 1e-10);
}

// The same through the public helper at h != 1: int W(r, h) d^3r = 1 tests the h^-3 scaling.
TYPED_TEST(KernelTest, PhysicalKernelNormalisedForAnyH) {
  using K = typename TypeParam::Kernel;
  const double h = 0.37;
  double total = 0.0;
  const auto e = piece_edges<K>();
  for (std::size_t i = 0; i + 1 < e.size(); ++i)
    total += integrate(
        [h](double r) { return 4.0 * constants::pi * r * r * kernel_w<K>(r, 1.0 / h); },
        e[i] * h, e[i + 1] * h);
  EXPECT_NEAR(total, 1.0, 1e-10);
}

// Central differences with step s err by s^2/6 |w'''| (valid across knots too: every kernel is
// at least C2, so w'' is Lipschitz with constant max|w'''|) plus the roundoff of two values
// divided by 2s.
TYPED_TEST(KernelTest, DerivativeMatchesFiniteDifferences) {
  using K = typename TypeParam::Kernel;
  const double s = 1e-6;
  const double tol = s * s / 6.0 * kMaxD3 + kRoundoffW / s;  // 1.7e-10 + 6e-8
  for (double q : sample_points<K>()) {
    const double fd = (K::w(q + s) - K::w(q - s)) / (2.0 * s);
    EXPECT_NEAR(K::dw_dq(q), fd, tol) << "q = " << q;
  }
}

// dW/dr = w'(r/h) / h^4 against central differences in r; tolerance as above scaled by h^-4.
TYPED_TEST(KernelTest, PhysicalDerivativeMatchesFiniteDifferences) {
  using K = typename TypeParam::Kernel;
  const double h = 0.37, hi = 1.0 / h, s = 1e-6 * h;
  const double tol = (1e-12 / 6.0 * kMaxD3 + kRoundoffW / 1e-6) * std::pow(hi, 4);
  for (double q : sample_points<K>()) {
    const double r = q * h;
    const double fd = (kernel_w<K>(r + s, hi) - kernel_w<K>(r - s, hi)) / (2.0 * s);
    EXPECT_NEAR(kernel_dw_dr<K>(r, hi), fd, tol) << "r/h = " << q;
  }
  EXPECT_EQ(kernel_w<K>(1.0001 * h, hi), 0.0);
  EXPECT_EQ(kernel_w<K>(1.5 * h, hi), 0.0);
  EXPECT_EQ(kernel_dw_dr<K>(1.5 * h, hi), 0.0);
}

// Left and right limits agree at every knot and at q = 1 (where the right side is W = 0): the
// two evaluations are one ulp apart, so they differ by roundoff only (~1e-13, 1e-12 for dw/dq).
TYPED_TEST(KernelTest, ContinuousAtKnots) {
  using K = typename TypeParam::Kernel;
  for (double k : piece_edges<K>()) {
    if (k == 0.0) continue;
    const double left = std::nextafter(k, 0.0);
    EXPECT_NEAR(K::w(left), K::w(k), 2.0 * kRoundoffW) << "knot " << k;
    EXPECT_NEAR(K::dw_dq(left), K::dw_dq(k), 2.0 * kRoundoffDw) << "knot " << k;
  }
}

// No jump anywhere, also at break points missing from K::knots: over each interval [a, a+d] of a
// grid covering [0, 1], w(a+d) - w(a) equals the trapezoid rule for int w' to d^3/12 max|w'''|
// (~8e-8 for d = 1e-3); a jump J in w or J' in w' shows as J or J' d / 2.
TYPED_TEST(KernelTest, NoHiddenJumps) {
  using K = typename TypeParam::Kernel;
  const int n = 1000;
  const double d = 1.0 / n, tol = d * d * d / 12.0 * kMaxD3 + 2.0 * kRoundoffW + d * kRoundoffDw;
  for (int i = 0; i < n; ++i) {
    const double a = i * d, b = a + d;
    const double trapezoid = 0.5 * d * (K::dw_dq(a) + K::dw_dq(b));
    EXPECT_NEAR(K::w(b) - K::w(a), trapezoid, tol) << "interval at q = " << a;
  }
}

// w >= 0, dw/dq <= 0 on [0, 1] (up to roundoff), W = 0 and dW/dq = 0 from q = 1 on.
TYPED_TEST(KernelTest, NonNegativeMonotoneCompact) {
  using K = typename TypeParam::Kernel;
  for (double q : sample_points<K>()) {
    EXPECT_GE(K::w(q), 0.0) << "q = " << q;
    EXPECT_LE(K::dw_dq(q), kRoundoffDw) << "q = " << q;
  }
  EXPECT_GT(K::w(0.0), 0.0);
  for (double q : {1.0, 1.0 + 1e-12, 1.5, 10.0}) {
    EXPECT_EQ(K::w(q), 0.0);
    EXPECT_EQ(K::dw_dq(q), 0.0);
  }
}

// Smooth kernels are flat at the centre (dw/dq(0) = 0, which lets close pairs form); core-triangle
// kernels keep their steepest slope there: dw/dq is constant on [0, q_c] and equal to the
// extremum of the outer derivative, where w'' = 0, so dw/dq(q_c + d) - dw/dq(q_c) = O(d^2).
TYPED_TEST(KernelTest, CentralSlope) {
  using K = typename TypeParam::Kernel;
  if constexpr (HasCore<K>) {
    const double slope = K::dw_dq(0.0);
    EXPECT_LT(slope, -0.5);
    for (double q : sample_points<K>()) {
      EXPECT_GE(K::dw_dq(q), slope - kRoundoffDw) << "q = " << q;
      if (q < K::core_radius) {
        EXPECT_NEAR(K::dw_dq(q), slope, kRoundoffDw) << "q = " << q;
      }
    }
    const double d = 1e-4;  // Taylor: |w'(q_c + d) - w'(q_c)| <= d^2/2 max|w'''| = 5e-6
    EXPECT_NEAR(K::dw_dq(K::core_radius + d), slope, d * d / 2.0 * kMaxD3);
  } else {
    EXPECT_NEAR(K::dw_dq(0.0), 0.0, kRoundoffDw);
  }
}

// Outside the core, a core-triangle kernel is its parent spline times a constant. The parents
// here are written independently of the kernel code: ratios agree to a few ulps (1e-12).
template <class K, class Parent>
void expect_proportional_outside_core(Parent parent, Parent parent_derivative) {
  const double c = K::w(0.5) / parent(0.5);
  for (int i = 0; i < 1000; ++i) {
    const double q = K::core_radius + (1.0 - K::core_radius) * i / 1000.0;
    EXPECT_NEAR(K::w(q) / parent(q), c, 1e-12 * c) << "q = " << q;
    EXPECT_NEAR(K::dw_dq(q) / parent_derivative(q), c, 1e-12 * c) << "q = " << q;
  }
}

double truncated_power(double base, int n) { return base > 0.0 ? std::pow(base, n) : 0.0; }

TEST(CoreTriangle, CubicIsTheCubicSplineOutsideTheCore) {
  using P = double (*)(double);
  expect_proportional_outside_core<CoreTriangleCubic, P>(
      [](double q) { return 2.0 * truncated_power(1 - q, 3) - 8.0 * truncated_power(0.5 - q, 3); },
      [](double q) {
        return -6.0 * truncated_power(1 - q, 2) + 24.0 * truncated_power(0.5 - q, 2);
      });
  EXPECT_DOUBLE_EQ(CoreTriangleCubic::core_radius, 1.0 / 3.0);
}

TEST(CoreTriangle, QuarticIsTheM5SplineOutsideTheCore) {
  using P = double (*)(double);
  expect_proportional_outside_core<CoreTriangleQuartic, P>(
      [](double q) {
        return truncated_power(1 - q, 4) - 5.0 * truncated_power(0.6 - q, 4) +
               10.0 * truncated_power(0.2 - q, 4);
      },
      [](double q) {
        return -4.0 * truncated_power(1 - q, 3) + 20.0 * truncated_power(0.6 - q, 3) -
               40.0 * truncated_power(0.2 - q, 3);
      });
}

TYPED_TEST(KernelTest, RegistryMatchesSpecification) {
  using K = typename TypeParam::Kernel;
  const Spec& spec = spec_of(TypeParam::type);
  EXPECT_EQ(std::string_view(K::name), spec.name);
  EXPECT_EQ(K::default_num_ngb, spec.num_ngb);
  EXPECT_EQ(kernel_name(TypeParam::type), spec.name);
  EXPECT_EQ(kernel_default_num_ngb(TypeParam::type), spec.num_ngb);
  EXPECT_EQ(parse_kernel_type(spec.name), TypeParam::type);
}

TYPED_TEST(KernelTest, DispatchCallsTheNamedKernel) {
  using K = typename TypeParam::Kernel;
  EXPECT_TRUE(dispatch_kernel(TypeParam::type, []<class D>(D) { return std::is_same_v<D, K>; }));
  EXPECT_EQ(dispatch_kernel(TypeParam::type, []<class D>(D) { return D::w(0.3); }), K::w(0.3));
  int calls = 0;  // a void-returning functor
  dispatch_kernel(TypeParam::type, [&calls](auto) { ++calls; });
  EXPECT_EQ(calls, 1);
}

TEST(KernelRegistry, NamesAreExactlyTheSpecifiedOnes) {
  const std::vector<std::string> names = kernel_names();
  std::set<std::string> expected;
  for (const Spec& s : kSpecs) expected.emplace(s.name);
  EXPECT_EQ(names.size(), expected.size());
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()), expected);
}

TEST(KernelRegistry, ParseAndNameRoundTrip) {
  for (const std::string& name : kernel_names())
    EXPECT_EQ(kernel_name(parse_kernel_type(name)), name);
}

TEST(KernelRegistry, UnknownNameThrows) {
  for (std::string_view bad : {"", "cubic_spline", "Cubic-Spline", "cubic-spline ", "wendland-c8",
                               "core-triangle"})
    EXPECT_THROW(parse_kernel_type(bad), std::invalid_argument) << "'" << bad << "'";
}

TEST(KernelRegistry, OutOfRangeTypeThrows) {
  EXPECT_THROW(dispatch_kernel(static_cast<KernelType>(99), [](auto) { return 0; }),
               std::invalid_argument);
}

}  // namespace
}  // namespace psph
