// The navigation stage: the linear Kalman filter's discretization in closed form and its
// consistency on its own model, the REMUS filters (pass-through, complementary, Kalman) on
// constructed signals and in the loop, the sensors' rates respected, and bad keys named.
#include "plants/remus100/navigation_filter.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>
#include <vector>

#include "afsmc/estimation/linear_kalman_filter.hpp"
#include "afsmc/random.hpp"
#include "afsmc_io/scenario_file.hpp"
#include "plants/remus100/assemble.hpp"
#include "rejected_key.hpp"

namespace {

using afsmc::estimation::LinearKalmanFilter;
using afsmc::estimation::LinearModel;
using Filter21 = afsmc::estimation::LinearKalmanFilter<2, 1>;
using afsmc::plants::remus100::FinVector;
using afsmc::plants::remus100::Measurement;
using afsmc::plants::remus100::NavigationConfig;
using afsmc::plants::remus100::NavigationFilter;
using afsmc::plants::remus100::NavigationKind;

// A double integrator (position, velocity) with white acceleration noise of density q.
LinearModel<2, 1> double_integrator(double q) {
  LinearModel<2, 1> m;
  m.A(0, 1) = 1.0;
  m.B[1] = 1.0;
  m.c[1] = 0.5;
  m.Q(1, 1) = q;
  m.measured = {0};
  m.R = {0.01};
  return m;
}

TEST(LinearKalmanFilter, DiscretizesExactly) {
  const double T = 0.1, q = 3.0;
  const LinearKalmanFilter<2, 1> f(double_integrator(q), T);
  // Φ = [1 T; 0 1], Γ = [T²/2, T]·(u, c), Q_d = q·[T³/3 T²/2; T²/2 T].
  EXPECT_NEAR(f.transition()(0, 0), 1.0, 1e-14);
  EXPECT_NEAR(f.transition()(0, 1), T, 1e-14);
  EXPECT_NEAR(f.transition()(1, 0), 0.0, 1e-14);
  EXPECT_NEAR(f.input_gain()[0], T * T / 2, 1e-14);
  EXPECT_NEAR(f.input_gain()[1], T, 1e-14);
  EXPECT_NEAR(f.drift()[0], 0.5 * T * T / 2, 1e-14);
  EXPECT_NEAR(f.process_noise()(0, 0), q * T * T * T / 3, 1e-13);
  EXPECT_NEAR(f.process_noise()(0, 1), q * T * T / 2, 1e-13);
  EXPECT_NEAR(f.process_noise()(1, 0), q * T * T / 2, 1e-13);
  EXPECT_NEAR(f.process_noise()(1, 1), q * T, 1e-13);
}

TEST(LinearKalmanFilter, RejectsBadNoises) {
  auto m = double_integrator(1.0);
  m.R = {0.0};
  EXPECT_THROW(Filter21(m, 0.1), afsmc::ParameterError);
  m = double_integrator(-1.0);
  EXPECT_THROW(Filter21(m, 0.1), afsmc::ParameterError);
  m = double_integrator(1.0);
  EXPECT_THROW(Filter21(m, 0.0), afsmc::ParameterError);
}

// On the model it assumes, the filter is consistent: the estimation error's normalized square
// (NEES, εᵀ·P⁻¹·ε) averages the state count, and its variance is below the measurement's.
TEST(LinearKalmanFilter, IsConsistentOnItsOwnModel) {
  auto m = double_integrator(0.5);
  m.c[1] = 0.0;
  const double T = 0.05;
  LinearKalmanFilter<2, 1> f(m, T);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(f.process_noise());
  const Eigen::Matrix2d sqrt_Q = eig.eigenvectors() *
                                 eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() *
                                 eig.eigenvectors().transpose();
  afsmc::NormalGenerator w(11), v(12);
  Eigen::Vector2d x(1.0, 0.0);
  f.initialize(Eigen::Vector2d(x[0] + 0.1 * v(), 0.0), Eigen::Vector2d(0.01, 1.0).asDiagonal());
  const int n = 20000;
  double nees = 0.0, position_error2 = 0.0;
  for (int k = 1; k <= n; ++k) {
    const double u = std::sin(0.01 * k);
    x = f.transition() * x + f.input_gain() * u + sqrt_Q * Eigen::Vector2d(w(), w());
    f.predict(u);
    f.update(0, x[0] + 0.1 * v());
    const Eigen::Vector2d e = x - f.state();
    nees += e.dot(f.covariance().inverse() * e);
    position_error2 += e[0] * e[0];
  }
  // Mean NEES of a consistent filter: 2 (a χ² with 2 degrees of freedom; its average over 2·10⁴
  // correlated samples lies within a few percent).
  EXPECT_NEAR(nees / n, 2.0, 0.15);
  EXPECT_LT(std::sqrt(position_error2 / n), 0.1);
}

NavigationFilter filter(NavigationKind kind, const std::array<int, 5>& every = {1, 1, 1, 1, 1}) {
  NavigationConfig c;
  c.kind = kind;
  return {c, {}, 1.54, every, 0.01};
}

TEST(NavigationFilter, PassThroughIsTheMeasurementAndLogsNothing) {
  NavigationFilter f;
  const Measurement m{10.0, 0.1, 0.2, 0.3, 0.4};
  const Measurement e = f.estimate(m, FinVector(0.1, 0.2));
  EXPECT_EQ(e.as_array(), m.as_array());
  std::vector<std::string> names;
  f.columns(names);
  EXPECT_TRUE(names.empty());
}

TEST(NavigationFilter, ComplementaryConvergesToAConstantAttitudeAndAClimbWithoutOffset) {
  NavigationFilter f = filter(NavigationKind::complementary);
  // A true climb at 0.05 m/s with θ = 0.02 rad: ż = −u0·sin θ + w, w unknown to the filter.
  const double theta = 0.02, w = 0.08, zdot = -1.54 * std::sin(theta) + w;
  Measurement e;
  for (int k = 0; k < 6000; ++k)
    e = f.estimate({10.0 + zdot * 0.01 * k, theta, 0.0, 3.1, 0.0}, FinVector::Zero());
  EXPECT_NEAR(e.theta, theta, 1e-9);
  EXPECT_NEAR(e.psi, 3.1, 1e-9);
  EXPECT_NEAR(e.z, 10.0 + zdot * 0.01 * 5999, 1e-6);
  std::vector<std::string> names;
  f.columns(names);
  EXPECT_EQ(names.back(), "z_rate_bias_hat");
}

TEST(NavigationFilter, ComplementaryWrapsTheHeadingInnovation) {
  NavigationFilter f = filter(NavigationKind::complementary);
  (void)f.estimate({0.0, 0.0, 0.0, 3.1, 0.0}, FinVector::Zero());
  // The heading crosses ±π: the estimate moves by the short way, not by −2π.
  const Measurement e = f.estimate({0.0, 0.0, 0.0, -3.1, 0.0}, FinVector::Zero());
  EXPECT_GT(e.psi, 3.1);
  EXPECT_LT(e.psi, 3.1 + 0.1);
}

TEST(NavigationFilter, UsesASensorOnlyWhenItSamples) {
  // Depth every 10th period: a reading that changes in between (it cannot, from a held sensor)
  // is not used until the sensor's next sample.
  for (NavigationKind kind : {NavigationKind::complementary, NavigationKind::kalman}) {
    NavigationFilter f = filter(kind, {10, 1, 1, 1, 1});
    Measurement e;
    for (int k = 0; k < 5; ++k)
      e = f.estimate({10.0, 0.0, 0.0, 0.0, 0.0}, FinVector::Zero());
    const double before = e.z;
    e = f.estimate({12.0, 0.0, 0.0, 0.0, 0.0}, FinVector::Zero());  // period 5: not a sample
    EXPECT_NEAR(e.z, before, 1e-3);
    for (int k = 6; k < 11; ++k)
      e = f.estimate({12.0, 0.0, 0.0, 0.0, 0.0}, FinVector::Zero());  // period 10 is one
    EXPECT_GT(e.z, before + 0.1);
  }
}

TEST(NavigationFilter, KalmanLogsItsDisturbances) {
  const NavigationFilter f = filter(NavigationKind::kalman);
  std::vector<std::string> names;
  f.columns(names);
  EXPECT_EQ(names, (std::vector<std::string>{"z_hat", "theta_hat", "q_hat", "psi_hat", "r_hat",
                                             "heave_hat", "pitch_disturbance_hat",
                                             "yaw_disturbance_hat"}));
}

// In the loop, on robust-disturbed with noisy sensors, each estimate is closer to the truth than
// the sensor that measures it: RMS error over the last 100 s below 70 % of the sensor's noise
// (the yaw rate's is the largest, ≈ 57 %: the plant's fins are twice the filter's model).
TEST(NavigationFilter, EstimatesBeatTheSensorsInTheLoop) {
#ifdef AFSMC_SANITIZED_BUILD
  // Two 200 s flights that check numbers; the stored summary of noisy-sensors.toml and the
  // no-allocation cases fly both filters under the sanitizers.
  GTEST_SKIP() << "a whole flight's statistics: Release builds only";
#endif
  const std::vector<std::string> noise{"sensors.z_m=0.02", "sensors.theta_deg=0.1",
                                       "sensors.q_deg_s=0.2", "sensors.psi_deg=0.1",
                                       "sensors.r_deg_s=0.2"};
  const double sigma[] = {0.02, 0.1, 0.2, 0.1, 0.2};
  const char* truth[] = {"z", "theta", "q", "psi", "r"};
  const char* estimate[] = {"z_hat", "theta_hat", "q_hat", "psi_hat", "r_hat"};
  const double scale[] = {1.0, 180.0 / M_PI, 180.0 / M_PI, 180.0 / M_PI, 180.0 / M_PI};
  for (const char* kind : {"complementary", "kalman"}) {
    std::vector<std::string> sets = noise;
    sets.push_back(std::string("estimator.kind=") + kind);
    const auto run = afsmc::io::prepare_run(
        std::filesystem::path(AFSMC_SOURCE_DIR) / "scenarios" / "robust-disturbed.toml", sets);
    const auto& log = run->record();
    run->run();
    ASSERT_EQ(run->status().code, afsmc::sim::RunStatus::Code::finished);
    const auto t = log.column("t");
    for (int i = 0; i < 5; ++i) {
      const auto x = log.column(truth[i]), x_hat = log.column(estimate[i]);
      double sum = 0.0;
      int n = 0;
      for (std::size_t k = 0; k < t.size(); ++k)
        if (t[k] >= 100.0) {
          sum += std::pow((x_hat[k] - x[k]) * scale[i], 2);
          ++n;
        }
      EXPECT_LT(std::sqrt(sum / n), 0.7 * sigma[i]) << kind << " " << truth[i];
    }
  }
}

TEST(NavigationFilter, BadKeysAreNamed) {
  const auto file = std::filesystem::path(AFSMC_SOURCE_DIR) / "scenarios" / "robust-disturbed.toml";
  const auto rejects = [&](const std::vector<std::string>& sets, const std::string& key) {
    expect_rejected_naming(file, sets, key);
  };
  rejects({"estimator.kind=luenberger"}, "estimator.kind");
  rejects({"estimator.kind=kalman", "estimator.kalman.z_m=0"}, "estimator.kalman.z_m");
  rejects({"estimator.kalman.heave_walk_mps_sqrt_s=-1"}, "estimator.kalman.heave_walk_mps_sqrt_s");
  // A depth filter faster than its sensor samples.
  rejects({"estimator.kind=complementary", "sensors.depth_rate_hz=1",
           "estimator.complementary.depth_time_constant_s=1"},
          "estimator.complementary.depth_time_constant_s");
}

}  // namespace
