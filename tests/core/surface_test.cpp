// Sliding surfaces: Eq. (5) Hurwitz surfaces, the backstepping chain builder of Eqs. (15)–(31),
// and the REMUS instances Eq. (80) (pitch) and Eq. (86) (yaw).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <random>
#include <vector>

#include "afsmc/math/angle.hpp"
#include "afsmc/surface/backstepping_surface.hpp"
#include "afsmc/surface/hurwitz_surface.hpp"
#include "plants/remus100/surfaces.hpp"

namespace {

using afsmc::BacksteppingForm;
using afsmc::ErrorVector;
using afsmc::LinearSurface;

TEST(IsHurwitz, KnownPolynomials) {
  EXPECT_TRUE(afsmc::is_hurwitz(std::vector<double>{2.0}));              // λ + 2
  EXPECT_FALSE(afsmc::is_hurwitz(std::vector<double>{-1.0}));            // λ − 1
  EXPECT_TRUE(afsmc::is_hurwitz(std::vector<double>{2.0, 3.0}));         // (λ+1)(λ+2)
  EXPECT_FALSE(afsmc::is_hurwitz(std::vector<double>{1.0, 0.0}));        // λ² + 1: on the axis
  EXPECT_TRUE(afsmc::is_hurwitz(std::vector<double>{6.0, 11.0, 6.0}));   // (λ+1)(λ+2)(λ+3)
  EXPECT_FALSE(afsmc::is_hurwitz(std::vector<double>{10.0, 1.0, 1.0}));  // a2·a1 < a0
}

TEST(IsHurwitz, AgreesWithEigenvaluesOfTheCompanionMatrix) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coef(-2.0, 8.0);
  std::uniform_int_distribution<int> degree(1, 6);
  int hurwitz = 0;
  for (int k = 0; k < 3000; ++k) {
    const int n = degree(rng);
    std::vector<double> a(n);
    for (auto& x : a)
      x = coef(rng);
    Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i + 1 < n; ++i)
      companion(i + 1, i) = 1.0;
    for (int i = 0; i < n; ++i)
      companion(i, n - 1) = -a[i];
    const auto eig = companion.eigenvalues();
    const double max_re = eig.real().maxCoeff();
    if (std::abs(max_re) < 1e-6) continue;  // too close to call numerically
    ASSERT_EQ(afsmc::is_hurwitz(a), max_re < 0.0) << "k = " << k;
    hurwitz += max_re < 0.0;
  }
  EXPECT_GT(hurwitz, 100);  // both outcomes were exercised
}

TEST(HurwitzSurface, CoefficientsOfEquation5) {
  const std::array<double, 2> beta{6.0, 5.0};  // λ² + 5λ + 6
  const LinearSurface s = afsmc::hurwitz_surface(beta);
  ASSERT_EQ(s.order(), 3);
  ErrorVector e(3);
  e << 1.0, 2.0, 3.0;  // [ỹ, ỹ', ỹ'']
  EXPECT_DOUBLE_EQ(s(e), 6.0 * 1.0 + 5.0 * 2.0 + 3.0);
  const std::array<double, 2> bad{-1.0, 1.0};
  EXPECT_THROW((void)afsmc::hurwitz_surface(bad), afsmc::ParameterError);
}

TEST(BacksteppingSurface, ReproducesEquation80ExactlyForRandomGains) {
  std::mt19937_64 rng(80);
  std::uniform_real_distribution<double> gain(0.01, 5.0), speed(0.1, 3.0);
  for (int k = 0; k < 10000; ++k) {
    const double k1 = gain(rng), k2 = gain(rng), u0 = speed(rng);
    const LinearSurface s = afsmc::plants::remus100::pitch_surface(k1, k2, u0);
    ASSERT_EQ(s.order(), 3);
    // Eq. (80): s_p = q̃ + (k2 + k1·u0)·θ̃ − k1·k2·z̃ over [z̃, θ̃, q̃]
    ASSERT_EQ(s.coefficients[0], -k1 * k2);
    ASSERT_EQ(s.coefficients[1], k2 + k1 * u0);
    ASSERT_EQ(s.coefficients[2], 1.0);
  }
}

TEST(BacksteppingSurface, YawSurfaceIsEquation86) {
  const LinearSurface s = afsmc::plants::remus100::yaw_surface(0.7);
  ASSERT_EQ(s.order(), 2);
  EXPECT_EQ(s.coefficients[0], 0.7);
  EXPECT_EQ(s.coefficients[1], 1.0);
}

// On s = 0 the chain's errors must decay. Close the chain ε̃'_{i−1} = a_i ε̃_i with ε̃_n from
// s = 0 and check the eigenvalues: in the paper form they are exactly −|a_1|k_1, −k_2, …, −k_n
// (triangular error dynamics); in the textbook form they are stable too.
Eigen::MatrixXd sliding_dynamics(const std::vector<double>& a, const LinearSurface& s) {
  const int n = static_cast<int>(a.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);  // states ε̃_0 … ε̃_{n−1}
  for (int i = 0; i + 1 < n; ++i)
    A(i, i + 1) = a[i];
  for (int j = 0; j < n; ++j)
    A(n - 1, j) += a[n - 1] * -s.coefficients[j];  // ε̃_n = −Σ c_j ε̃_j
  return A;
}

TEST(BacksteppingSurface, SlidingDynamicsHaveTheDesignedRates) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> mag(0.2, 3.0), gain(0.1, 4.0);
  std::uniform_int_distribution<int> length(1, 5), coin(0, 1);
  for (int k = 0; k < 2000; ++k) {
    const int n = length(rng);
    std::vector<double> a(n), g(n);
    for (int i = 0; i < n; ++i) {
      a[i] = (coin(rng) ? 1.0 : -1.0) * mag(rng);
      g[i] = gain(rng);
    }
    const auto paper = afsmc::backstepping_surface(a, g, BacksteppingForm::paper);
    std::vector<double> expected{-std::abs(a[0]) * g[0]};
    for (int i = 1; i < n; ++i)
      expected.push_back(-g[i]);
    std::vector<double> got;
    const Eigen::VectorXcd eig = sliding_dynamics(a, paper).eigenvalues();
    for (int i = 0; i < n; ++i) {
      ASSERT_NEAR(eig[i].imag(), 0.0, 1e-6 * (1.0 + std::abs(eig[i].real())));
      got.push_back(eig[i].real());
    }
    std::sort(expected.begin(), expected.end());
    std::sort(got.begin(), got.end());
    for (int i = 0; i < n; ++i)
      ASSERT_NEAR(got[i], expected[i], 1e-6 * (1.0 + std::abs(expected[i])));

    const auto textbook = afsmc::backstepping_surface(a, g, BacksteppingForm::textbook);
    ASSERT_EQ(textbook.coefficients[n], 1.0);
    ASSERT_LT(sliding_dynamics(a, textbook).eigenvalues().real().maxCoeff(), 0.0);
  }
}

TEST(BacksteppingSurface, RejectsBadChains) {
  const std::array<double, 2> links{-1.5, 1.0}, zero_link{0.0, 1.0};
  const std::array<double, 2> gains{0.1, 1.0}, negative{0.1, -1.0};
  const std::array<double, 1> one{1.0};
  EXPECT_NO_THROW((void)afsmc::backstepping_surface(links, gains));
  EXPECT_THROW((void)afsmc::backstepping_surface(zero_link, gains), afsmc::ParameterError);
  EXPECT_THROW((void)afsmc::backstepping_surface(links, negative), afsmc::ParameterError);
  EXPECT_THROW((void)afsmc::backstepping_surface(links, one), afsmc::ParameterError);
  EXPECT_THROW((void)afsmc::plants::remus100::pitch_surface(0.1, 1.0, 0.0), afsmc::ParameterError);
  EXPECT_THROW((void)afsmc::plants::remus100::yaw_surface(std::nan("")), afsmc::ParameterError);
}

TEST(RemusSurfaces, YawErrorWrapsHeading) {
  const auto e =
      afsmc::plants::remus100::yaw_errors(afsmc::deg2rad(170.0), afsmc::deg2rad(-170.0), 0.0, 0.0);
  EXPECT_NEAR(afsmc::rad2deg(e[0]), -20.0, 1e-12);
  const LinearSurface s = afsmc::plants::remus100::yaw_surface(1.0);
  EXPECT_NEAR(s(e), afsmc::deg2rad(-20.0), 1e-12);
}

TEST(RemusSurfaces, PitchSurfaceSteadyStateIsNoseDownWhenShallow) {
  // docs/design.md §3.1: s_p = 0 with q = 0 ⇒ θ = −k1·k2·z̃/(k2 + k1·u0) < 0 for z < z_d.
  const double k1 = 0.15, k2 = 1.0, u0 = 1.54;
  const LinearSurface s = afsmc::plants::remus100::pitch_surface(k1, k2, u0);
  const double z = 4.0, z_d = 10.0;
  const double theta = -k1 * k2 * (z_d - z) / (k2 + k1 * u0);
  EXPECT_LT(theta, 0.0);
  EXPECT_NEAR(s(afsmc::plants::remus100::pitch_errors(z_d, z, 0.0, theta, 0.0, 0.0)), 0.0, 1e-15);
}

}  // namespace
