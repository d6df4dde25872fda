// The REMUS 100 6-DOF plant (Prestero 2001; docs/plant.md): mass matrix, straight running,
// roll offset, fin signs, linearization and open-loop instability, fin factor, current.
#include "plants/remus100/remus100.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string_view>
#include <utility>

#include "afsmc/math/angle.hpp"
#include "afsmc/random.hpp"
#include "plant_test_support.hpp"

namespace {

using afsmc::plants::remus100::FinVector;
using afsmc::plants::remus100::Matrix6d;
using afsmc::plants::remus100::Remus100;
using afsmc::plants::remus100::Remus100Coefficients;
using afsmc::plants::remus100::State;
using afsmc::plants::remus100::StateIndex;
using afsmc::plants::remus100::Vector6d;
using plant_test::Rk4;

using Matrix12d = Eigen::Matrix<double, 12, 12>;

//! Central-difference Jacobian ∂f/∂x of the plant derivative.
Matrix12d numerical_jacobian(const Remus100& plant, const State& x, const FinVector& fins) {
  constexpr double kStep = 1e-6;
  Matrix12d jacobian;
  for (int j = 0; j < 12; ++j) {
    State plus = x, minus = x;
    plus[j] += kStep;
    minus[j] -= kStep;
    jacobian.col(j) = (plant.derivative(plus, fins) - plant.derivative(minus, fins)) / (2 * kStep);
  }
  return jacobian;
}

//! The eigenvalues λ = tr/2 ± √(tr²/4 − det) of a 2×2 matrix with real ones (tr²/4 > det).
std::pair<double, double> real_eigenvalues(const Eigen::Matrix2d& a) {
  const double half_trace = a.trace() / 2, discriminant = half_trace * half_trace - a.determinant();
  EXPECT_GT(discriminant, 0.0);
  const double root = std::sqrt(std::max(discriminant, 0.0));
  return {half_trace - root, half_trace + root};
}

State straight_running(double u) {
  State x = State::Zero();
  x[StateIndex::u] = u;
  return x;
}

TEST(Remus100, MassMatrixIsSymmetricPositiveDefiniteAndInvertedOnce) {
  const Remus100 plant;
  const Matrix6d& m = plant.mass_matrix();
  EXPECT_EQ((m - m.transpose()).cwiseAbs().maxCoeff(), 0.0);
  // Symmetric, so positive definite exactly when its Cholesky factorization exists.
  EXPECT_EQ(Eigen::LLT<Matrix6d>(m).info(), Eigen::Success);
  EXPECT_LT((m * plant.inverse_mass_matrix() - Matrix6d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  // Entries of the mass matrix of docs/plant.md ("Structure of the equations").
  const Remus100Coefficients c;
  EXPECT_DOUBLE_EQ(m(0, 0), c.m - c.Xudot);
  EXPECT_DOUBLE_EQ(m(0, 4), c.m * c.zg);
  EXPECT_DOUBLE_EQ(m(1, 3), -c.m * c.zg);
  EXPECT_DOUBLE_EQ(m(1, 5), -c.Yrdot);
  EXPECT_DOUBLE_EQ(m(2, 4), -c.Zqdot);
  EXPECT_DOUBLE_EQ(m(3, 3), c.Ixx - c.Kpdot);
  EXPECT_DOUBLE_EQ(m(5, 5), c.Izz - c.Nrdot);
}

//! The coefficients with every hydrodynamic coefficient, the propeller and W, B at zero: what is
//! left of τ is rigid-body physics, with the CG at r_g (|r_g| small enough that the inertia about
//! the CG, I_o − m·S(r_g)ᵀS(r_g), stays positive: M_RB ≻ 0).
Remus100Coefficients rigid_body_only(double xg, double yg, double zg) {
  Remus100Coefficients c;
  for (const auto& field : afsmc::plants::remus100::kRemus100Fields) {
    const std::string_view n = field.name;
    if (n != "m" && n != "Ixx" && n != "Iyy" && n != "Izz" && n != "rho" && n != "g") {
      c.*(field.member) = 0.0;
    }
  }
  c.xg = xg;
  c.yg = yg;
  c.zg = zg;
  return c;
}

// Each velocity term of thesis eq. 6.7 that is not a hydrodynamic coefficient is rigid-body
// Coriolis: with the coefficients at zero, τ must equal Fossen's vector form of the Newton–Euler
// equations about the origin (products of inertia zero):
//   f = −m[ω × v + ω × (ω × r_g)],   m_o = −ω × (I_o ω) − m·r_g × (ω × v).
// This is what fixes the sign of the sway term −m·zg·qr (the paper prints +) and the yg terms.
TEST(Remus100, RigidBodyTermsMatchFossensVectorForm) {
  afsmc::Xoshiro256ss rng(5);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * afsmc::uniform01(rng); };
  for (int sample = 0; sample < 200; ++sample) {
    const Remus100Coefficients c =
        rigid_body_only(uniform(-0.04, 0.04), uniform(-0.04, 0.04), uniform(-0.04, 0.04));
    const Remus100 plant(c);
    Vector6d nu;
    for (int i = 0; i < 6; ++i)
      nu[i] = uniform(-2, 2);
    const Eigen::Vector3d v = nu.head<3>(), omega = nu.tail<3>(), r_g(c.xg, c.yg, c.zg);
    const Eigen::Vector3d inertia_omega(c.Ixx * omega[0], c.Iyy * omega[1], c.Izz * omega[2]);
    Vector6d expected;
    expected.head<3>() = -c.m * (omega.cross(v) + omega.cross(omega.cross(r_g)));
    expected.tail<3>() = -omega.cross(inertia_omega) - c.m * r_g.cross(omega.cross(v));
    const auto trig = afsmc::EulerTrig::from(Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), 0.3));
    const Vector6d tau = plant.forces(nu, trig, FinVector::Zero());
    ASSERT_LT((tau - expected).cwiseAbs().maxCoeff(), 1e-12) << "nu = " << nu.transpose();
  }
}

// Hydrostatics: weight W at r_g and buoyancy B at r_b, both vertical in NED, as body forces and
// moments about the origin (the signs of K_HS and N_HS that the thesis print flips).
TEST(Remus100, HydrostaticsAreWeightAndBuoyancyAtTheirPoints) {
  afsmc::Xoshiro256ss rng(6);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * afsmc::uniform01(rng); };
  for (int sample = 0; sample < 200; ++sample) {
    Remus100Coefficients c =
        rigid_body_only(uniform(-0.04, 0.04), uniform(-0.04, 0.04), uniform(-0.04, 0.04));
    c.xb = uniform(-0.1, 0.1);
    c.yb = uniform(-0.1, 0.1);
    c.zb = uniform(-0.1, 0.1);
    c.W = uniform(250, 350);
    c.B = uniform(250, 350);
    const Remus100 plant(c);
    const Eigen::Vector3d euler(uniform(-3, 3), uniform(-1.4, 1.4), uniform(-3, 3));
    const Eigen::Vector3d down_body =
        afsmc::rotation_ned_from_body(euler).transpose() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d weight = c.W * down_body, buoyancy = -c.B * down_body;
    const Eigen::Vector3d r_g(c.xg, c.yg, c.zg), r_b(c.xb, c.yb, c.zb);
    Vector6d expected;
    expected.head<3>() = weight + buoyancy;
    expected.tail<3>() = r_g.cross(weight) + r_b.cross(buoyancy);
    const Vector6d tau = plant.hydrostatic_forces(afsmc::EulerTrig::from(euler));
    ASSERT_LT((tau - expected).cwiseAbs().maxCoeff(), 1e-12) << "euler = " << euler.transpose();
  }
}

TEST(Remus100, DerivativeIsFiniteForRandomBoundedStates) {
  const Remus100 plant;
  afsmc::Xoshiro256ss rng(20240611);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * afsmc::uniform01(rng); };
  for (int sample = 0; sample < 20000; ++sample) {
    State x;
    x << uniform(-3, 3), uniform(-1, 1), uniform(-1, 1), uniform(-2, 2), uniform(-2, 2),
        uniform(-2, 2), uniform(-1e3, 1e3), uniform(-1e3, 1e3), uniform(-10, 300),
        uniform(-std::numbers::pi, std::numbers::pi), uniform(-1.4, 1.4),
        uniform(-2 * std::numbers::pi, 2 * std::numbers::pi);
    const FinVector fins(uniform(-0.3, 0.3), uniform(-0.3, 0.3));
    const Eigen::Vector3d current(uniform(-1, 1), uniform(-1, 1), uniform(-0.2, 0.2));
    const State dx = plant.derivative(x, fins, current);
    ASSERT_TRUE(dx.allFinite()) << "sample " << sample << ": x = " << x.transpose();
  }
}

// Straight running with the vertical, roll and surge–pitch loads removed: B = W (no net buoyancy),
// Kprop = 0 (no propeller torque) and zg = 0 (the mass matrix's m·zg couples surge acceleration
// into pitch; see the next test). From u = 0.5 m/s with fins at 0 the motion is pure surge and
// u → √(Xprop/−Xu|u|) = 1.544 m/s.
TEST(Remus100StraightRunning, StaysInSurgeAndSettlesAtThePropellerSpeed) {
  Remus100Coefficients c;
  c.B = c.W;
  c.Kprop = 0.0;
  c.zg = 0.0;
  const Remus100 plant(c);
  State x = straight_running(0.5);
  Rk4 rk4;
  const double h = 0.01;
  double max_off_surge = 0.0;
  for (int k = 0; k < 10000; ++k) {  // 100 s, ≈ 16 surge time constants
    plant_test::rk4_step(rk4, plant, x, FinVector::Zero(), Eigen::Vector3d::Zero(), k * h, h);
    for (const Eigen::Index i :
         {StateIndex::v, StateIndex::w, StateIndex::p, StateIndex::q, StateIndex::r,
          StateIndex::phi, StateIndex::theta, StateIndex::psi, StateIndex::y, StateIndex::z}) {
      max_off_surge = std::max(max_off_surge, std::abs(x[i]));
    }
  }
  EXPECT_LE(max_off_surge, 1e-12);
  const double u_steady = std::sqrt(c.Xprop / -c.Xuu);
  EXPECT_NEAR(u_steady, 1.544, 5e-4);
  EXPECT_NEAR(x[StateIndex::u], u_steady, 0.005 * u_steady);
  EXPECT_GT(x[StateIndex::x], 100.0);  // it travelled north
}

// With the canonical zg = 0.0196 m, B = W and Kprop = 0 the lateral motion still stays exactly
// zero (port–starboard symmetry), but the surge acceleration pitches the vehicle: M couples u̇ and
// q̇ through m·zg, so q̇(0) = (M⁻¹)_{q,u}·X ≠ 0, and the pitch mode is unstable (Munk moment).
TEST(Remus100StraightRunning, SurgeAccelerationPitchesThroughTheMassMatrixCoupling) {
  Remus100Coefficients c;
  c.B = c.W;
  c.Kprop = 0.0;
  const Remus100 plant(c);
  State x = straight_running(0.5);
  const State dx = plant.derivative(x, FinVector::Zero());
  const double surge_force = c.Xuu * 0.25 + c.Xprop;
  EXPECT_DOUBLE_EQ(dx[StateIndex::q], plant.inverse_mass_matrix()(4, 0) * surge_force);
  EXPECT_LT(dx[StateIndex::q], -1e-3);  // accelerating forward with the CG below: nose down
  Rk4 rk4;
  double max_lateral = 0.0, max_pitch = 0.0;
  for (int k = 0; k < 3000; ++k) {
    plant_test::rk4_step(rk4, plant, x, FinVector::Zero(), Eigen::Vector3d::Zero(), k * 0.01, 0.01);
    for (const Eigen::Index i : {StateIndex::v, StateIndex::p, StateIndex::r, StateIndex::phi,
                                 StateIndex::psi, StateIndex::y}) {
      max_lateral = std::max(max_lateral, std::abs(x[i]));
    }
    max_pitch = std::max(max_pitch, std::abs(x[StateIndex::theta]));
  }
  EXPECT_EQ(max_lateral, 0.0);
  EXPECT_GT(max_pitch, afsmc::deg2rad(1.0));
}

// With the propeller torque Kprop the vehicle rests in roll at φ0 with zg·W·sin φ0 = Kprop
// (thesis Tab. 8.1: −5°; measured −5.3°, §4.6.2). The open-loop vehicle is directionally
// unstable, so a test-only PD autopilot holds heading and pitch while roll settles freely.
TEST(Remus100StraightRunning, PropellerTorqueRollsToTheThesisAngle) {
  Remus100Coefficients c;
  c.B = c.W;
  const Remus100 plant(c);
  State x = straight_running(std::sqrt(c.Xprop / -c.Xuu));
  Rk4 rk4;
  const double h = 0.01;
  double phi_sum = 0.0;
  int phi_samples = 0;
  for (int k = 0; k < 20000; ++k) {  // 200 s; roll is lightly (quadratically) damped
    const FinVector fins = plant_test::pd_autopilot(x);
    plant_test::rk4_step(rk4, plant, x, fins, Eigen::Vector3d::Zero(), k * h, h);
    if (k >= 15000) {
      phi_sum += x[StateIndex::phi];
      ++phi_samples;
    }
  }
  const double phi_mean = phi_sum / phi_samples;
  const double phi_static = std::asin(c.Kprop / (c.zg * c.W - c.zb * c.B));
  std::printf("roll at rest: mean phi over the last 50 s = %.3f deg (static balance %.3f deg)\n",
              afsmc::rad2deg(phi_mean), afsmc::rad2deg(phi_static));
  EXPECT_LT(phi_mean, 0.0);  // rolls to port
  EXPECT_NEAR(phi_mean, phi_static, afsmc::deg2rad(0.05));
  const double phi0_thesis = afsmc::deg2rad(plant_test::reference_value("phi0_trim"));
  EXPECT_NEAR(phi0_thesis, afsmc::deg2rad(-5.0), 1e-12);
  EXPECT_NEAR(phi_mean, phi0_thesis, afsmc::deg2rad(0.5));  // −5.3° vs the table's −5°
}

TEST(Remus100FinSigns, SternPlanesPitchNoseDownAndDive) {
  Remus100Coefficients c;
  c.B = c.W;
  c.Kprop = 0.0;
  const Remus100 plant(c);
  const State x0 = straight_running(std::sqrt(c.Xprop / -c.Xuu));
  const FinVector fins(afsmc::deg2rad(5.0), 0.0);
  EXPECT_LT(plant.derivative(x0, fins)[StateIndex::q], 0.0);  // q̇ < 0 at once: nose down
  State x = x0;
  Rk4 rk4;
  for (int k = 0; k < 500; ++k) {
    plant_test::rk4_step(rk4, plant, x, fins, Eigen::Vector3d::Zero(), k * 0.01, 0.01);
  }
  EXPECT_LT(x[StateIndex::theta], afsmc::deg2rad(-2.0));
  EXPECT_GT(x[StateIndex::z], 0.1);  // depth increased
}

TEST(Remus100FinSigns, RudderTurnsToPort) {
  Remus100Coefficients c;
  c.B = c.W;
  c.Kprop = 0.0;
  const Remus100 plant(c);
  const State x0 = straight_running(std::sqrt(c.Xprop / -c.Xuu));
  const FinVector fins(0.0, afsmc::deg2rad(5.0));
  const State dx0 = plant.derivative(x0, fins);
  EXPECT_LT(dx0[StateIndex::r], 0.0);
  EXPECT_GT(dx0[StateIndex::v], 0.0);  // Y > 0: the fin force pushes the tail to starboard
  State x = x0;
  Rk4 rk4;
  for (int k = 0; k < 500; ++k) {
    plant_test::rk4_step(rk4, plant, x, fins, Eigen::Vector3d::Zero(), k * 0.01, 0.01);
  }
  EXPECT_LT(x[StateIndex::r], 0.0);
  EXPECT_LT(x[StateIndex::psi], afsmc::deg2rad(-5.0));  // heading decreased: port turn
}

// Linearization at straight running u = U: with ν = [U, v, w, 0, q, r], the sway–yaw rows are
//   [Y; N] ≈ [Yuv·U·v + (Yur − m)·U·r; Nuv·U·v + Nur·U·r]   (xg = 0)
// and the heave–pitch rows
//   [Z; M] ≈ [Zuw·U·w + (Zuq + m)·U·q; Muw·U·w + (Muq − m·xg)·U·q],
// so ∂(v̇, ṙ)/∂(v, r) ≈ M_vr⁻¹·[..] and ∂(ẇ, q̇)/∂(w, q) ≈ M_wq⁻¹·[..] with the 2×2 sub-blocks of M
// (the full M⁻¹ adds the small roll and surge couplings through m·zg).
TEST(Remus100Linearization, SwayYawAndHeavePitchBlocksMatchTheAnalyticForm) {
  const Remus100Coefficients c;
  const Remus100 plant(c);
  const double U = 1.54, m = c.m;
  const Matrix12d jacobian = numerical_jacobian(plant, straight_running(U), FinVector::Zero());

  Eigen::Matrix2d sway_yaw_mass, sway_yaw_forces, heave_pitch_mass, heave_pitch_forces;
  sway_yaw_mass << m - c.Yvdot, m * c.xg - c.Yrdot, m * c.xg - c.Nvdot, c.Izz - c.Nrdot;
  sway_yaw_forces << c.Yuv * U, (c.Yur - m) * U, c.Nuv * U, (c.Nur - m * c.xg) * U;
  heave_pitch_mass << m - c.Zwdot, -m * c.xg - c.Zqdot, -m * c.xg - c.Mwdot, c.Iyy - c.Mqdot;
  heave_pitch_forces << c.Zuw * U, (c.Zuq + m) * U, c.Muw * U, (c.Muq - m * c.xg) * U;
  const Eigen::Matrix2d sway_yaw_analytic = sway_yaw_mass.inverse() * sway_yaw_forces;
  const Eigen::Matrix2d heave_pitch_analytic = heave_pitch_mass.inverse() * heave_pitch_forces;

  const Eigen::Index v = StateIndex::v, r = StateIndex::r, w = StateIndex::w, q = StateIndex::q;
  Eigen::Matrix2d sway_yaw_numeric, heave_pitch_numeric;
  sway_yaw_numeric << jacobian(v, v), jacobian(v, r), jacobian(r, v), jacobian(r, r);
  heave_pitch_numeric << jacobian(w, w), jacobian(w, q), jacobian(q, w), jacobian(q, q);
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR(sway_yaw_numeric(i, j), sway_yaw_analytic(i, j),
                  0.05 * std::abs(sway_yaw_analytic(i, j)))
          << "sway-yaw (" << i << ", " << j << ")";
      EXPECT_NEAR(heave_pitch_numeric(i, j), heave_pitch_analytic(i, j),
                  0.05 * std::abs(heave_pitch_analytic(i, j)))
          << "heave-pitch (" << i << ", " << j << ")";
    }
  }
}

// The Munk moment (Muw = 24 kg, Nuv = −24 kg, from −(Zẇ − Xu̇) and −(Xu̇ − Yv̇)) outweighs the tail
// fins' restoring lift: det of the force block is negative, so a positive real eigenvalue.
TEST(Remus100Linearization, OpenLoopIsDirectionallyUnstableAtStraightRunning) {
  const Remus100 plant;
  const Matrix12d jacobian = numerical_jacobian(plant, straight_running(1.54), FinVector::Zero());
  Eigen::Matrix2d sway_yaw, heave_pitch;
  const Eigen::Index v = StateIndex::v, r = StateIndex::r, w = StateIndex::w, q = StateIndex::q;
  sway_yaw << jacobian(v, v), jacobian(v, r), jacobian(r, v), jacobian(r, r);
  heave_pitch << jacobian(w, w), jacobian(w, q), jacobian(q, w), jacobian(q, q);
  EXPECT_LT(sway_yaw.determinant(), 0.0);  // real eigenvalues of opposite signs
  EXPECT_LT(heave_pitch.determinant(), 0.0);
  EXPECT_GT(real_eigenvalues(sway_yaw).second, 0.5);
  EXPECT_GT(real_eigenvalues(heave_pitch).second, 0.5);
  // The full 12-state linearization keeps an unstable real eigenvalue (sway–yaw), and the
  // pitch restoring moment zg·W (5.9 N m/rad) only turns the heave–pitch one into an unstable
  // oscillatory pair. The characteristic polynomial p(λ) = det(λI − J) is monic of degree 12, so
  // p(λ) > 0 for λ large; p(0.5) < 0 puts a real root beyond 0.5 (an odd number of them: here
  // the sway–yaw one, a complex pair adding the factor |λ − μ|² > 0).
  const Matrix12d shifted = 0.5 * Matrix12d::Identity() - jacobian;
  EXPECT_LT(Eigen::PartialPivLU<Matrix12d>(shifted).determinant(), 0.0);
}

TEST(Remus100FinFactor, DoublesFinForcesAndMomentsExactly) {
  const Remus100 nominal;
  const Remus100 doubled({}, 2.0);
  EXPECT_EQ(doubled.fin_coefficient_factor(), 2.0);
  afsmc::Xoshiro256ss rng(7);
  for (int sample = 0; sample < 1000; ++sample) {
    const double u = 3.0 * afsmc::uniform01(rng) - 0.5;
    const FinVector fins(0.5 * afsmc::uniform01(rng) - 0.25, 0.5 * afsmc::uniform01(rng) - 0.25);
    const Vector6d f1 = nominal.fin_forces(u, fins);
    const Vector6d f2 = doubled.fin_forces(u, fins);
    ASSERT_EQ(f2, 2.0 * f1);  // bitwise: scaling by 2 is exact
    EXPECT_EQ(f1[0], 0.0);
    EXPECT_EQ(f1[3], 0.0);
    // In the derivative: the fin contribution M⁻¹·τ_fin doubles, everything else is unchanged.
    State x = State::Zero();
    x[StateIndex::u] = u;
    x[StateIndex::v] = 0.1 * afsmc::uniform01(rng);
    x[StateIndex::theta] = 0.2 * afsmc::uniform01(rng) - 0.1;
    const State without = nominal.derivative(x, FinVector::Zero());
    EXPECT_EQ(doubled.derivative(x, FinVector::Zero()), without);
    const State contribution1 = nominal.derivative(x, fins) - without;
    const State contribution2 = doubled.derivative(x, fins) - without;
    EXPECT_LE((contribution2 - 2.0 * contribution1).cwiseAbs().maxCoeff(),
              1e-12 * (1.0 + contribution1.cwiseAbs().maxCoeff()));
  }
  // The force values themselves: Zuuds·u²·δs etc.
  const Remus100Coefficients c;
  const Vector6d f = doubled.fin_forces(1.5, FinVector(0.1, -0.2));
  EXPECT_DOUBLE_EQ(f[1], 2.0 * c.Yuudr * 2.25 * -0.2);
  EXPECT_DOUBLE_EQ(f[2], 2.0 * c.Zuuds * 2.25 * 0.1);
  EXPECT_DOUBLE_EQ(f[4], 2.0 * c.Muuds * 2.25 * 0.1);
  EXPECT_DOUBLE_EQ(f[5], 2.0 * c.Nuudr * 2.25 * -0.2);
}

TEST(Remus100Validation, RejectsBadParameters) {
  EXPECT_THROW(Remus100({}, -1.0), afsmc::ParameterError);
  EXPECT_THROW(Remus100({}, std::nan("")), afsmc::ParameterError);
  Remus100Coefficients asymmetric;
  asymmetric.Yrdot = 2.5;
  try {
    const Remus100 plant(asymmetric);
    ADD_FAILURE() << "an asymmetric added-mass matrix was accepted";
  } catch (const afsmc::ParameterError& e) {
    EXPECT_EQ(e.parameter(), "Yrdot");
  }
  Remus100Coefficients indefinite;
  indefinite.Xudot = 40.0;  // m − Xu̇ < 0
  try {
    const Remus100 plant(indefinite);
    ADD_FAILURE() << "an indefinite mass matrix was accepted";
  } catch (const afsmc::ParameterError& e) {
    EXPECT_EQ(e.parameter(), "mass_matrix");
  }
  Remus100Coefficients massless;
  massless.m = 0.0;
  EXPECT_THROW(Remus100{massless}, afsmc::ParameterError);
}

// Changing the mass re-inverts M (the plant is rebuilt from its coefficients).
TEST(Remus100Validation, MassOverrideReinvertsTheMassMatrix) {
  Remus100Coefficients heavy;
  heavy.m = 40.0;
  const Remus100 plant(heavy);
  EXPECT_DOUBLE_EQ(plant.mass_matrix()(0, 0), 40.0 - heavy.Xudot);
  EXPECT_LT((plant.mass_matrix() * plant.inverse_mass_matrix() - Matrix6d::Identity())
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
  const State x = straight_running(1.0);
  EXPECT_NE(plant.derivative(x, FinVector::Zero())[StateIndex::u],
            Remus100().derivative(x, FinVector::Zero())[StateIndex::u]);
}

TEST(Remus100Kinematics, PositionAndEulerRatesFollowJ) {
  const Remus100 plant;
  State x = State::Zero();
  x.head<6>() << 1.2, 0.1, -0.05, 0.02, 0.03, -0.04;
  x.tail<3>() << 0.1, -0.2, 2.5;
  const State dx = plant.derivative(x, FinVector::Zero());
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(2.5, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_LT((dx.segment<3>(6) - rotation * x.head<3>()).cwiseAbs().maxCoeff(), 1e-14);
  // Θ̇ = T(Θ)·ω, checked through ω = T⁻¹Θ̇ (Fossen: T⁻¹ = [1 0 −sθ; 0 cφ cθsφ; 0 −sφ cθcφ]).
  const double sphi = std::sin(0.1), cphi = std::cos(0.1), stheta = std::sin(-0.2),
               ctheta = std::cos(-0.2);
  Eigen::Matrix3d t_inverse;
  t_inverse << 1, 0, -stheta, 0, cphi, ctheta * sphi, 0, -sphi, ctheta * cphi;
  EXPECT_LT((t_inverse * dx.tail<3>() - x.segment<3>(3)).cwiseAbs().maxCoeff(), 1e-15);
}

// A uniform current: drifting with the water (ν_r = 0) the vehicle feels exactly what it feels
// at rest in still water.
TEST(Remus100Current, DynamicsDependOnTheRelativeVelocityOnly) {
  const Remus100 plant;
  const Eigen::Vector3d current(0.3, -0.2, 0.05);
  State x = State::Zero();
  x.tail<3>() << 0.05, -0.1, 0.7;
  x.segment<3>(3) << 0.01, -0.02, 0.03;
  const Eigen::Matrix3d rotation = afsmc::rotation_ned_from_body(Eigen::Vector3d(x.tail<3>()));
  State drifting = x;
  drifting.head<3>() = rotation.transpose() * current;  // ν_r = [0 0 0 p q r]
  EXPECT_LT(
      afsmc::plants::remus100::relative_velocity(drifting, current).head<3>().cwiseAbs().maxCoeff(),
      1e-16);
  const State still = plant.derivative(x, FinVector(0.1, 0.1));
  const State carried = plant.derivative(drifting, FinVector(0.1, 0.1), current);
  // ν̇ = ν̇_r − ω × v_c,body; the kinematics add the current to the position rate.
  const Eigen::Vector3d current_body = rotation.transpose() * current;
  const Eigen::Vector3d omega = x.segment<3>(3);
  EXPECT_LT((carried.head<3>() + omega.cross(current_body) - still.head<3>()).cwiseAbs().maxCoeff(),
            1e-14);
  EXPECT_LT((carried.segment<3>(3) - still.segment<3>(3)).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((carried.segment<3>(6) - still.segment<3>(6) - current).cwiseAbs().maxCoeff(), 1e-15);
}

// A constant current carries the vehicle: from rest over ground (so the current hits it), the
// autopiloted vehicle settles at the same water-relative motion as in still water, and its
// earth-frame velocity is that of still water plus the current.
TEST(Remus100Current, ConstantCurrentCarriesTheVehicle) {
  const Remus100 plant;  // canonical: B − W = 7 N, Kprop
  const Eigen::Vector3d current(0.3, -0.4, 0.05);
  State still = straight_running(1.0), carried = straight_running(1.0);
  Rk4 rk4_still, rk4_carried;
  const double h = 0.01;
  for (int k = 0; k < 15000; ++k) {  // 150 s
    const FinVector fins_still = plant_test::pd_autopilot(still);
    const FinVector fins_carried = plant_test::pd_autopilot(carried);
    plant_test::rk4_step(rk4_still, plant, still, fins_still, Eigen::Vector3d::Zero(), k * h, h);
    plant_test::rk4_step(rk4_carried, plant, carried, fins_carried, current, k * h, h);
  }
  const Eigen::Vector3d ground_still = afsmc::plants::remus100::velocity_ned(still);
  const Eigen::Vector3d ground_carried = afsmc::plants::remus100::velocity_ned(carried);
  std::printf("carried by the current: |v_ground - (v_ground,still + v_c)| = %.1e m/s\n",
              (ground_carried - (ground_still + current)).norm());
  const Vector6d relative = afsmc::plants::remus100::relative_velocity(carried, current);
  const Eigen::Matrix3d rotation =
      afsmc::rotation_ned_from_body(Eigen::Vector3d(carried.tail<3>()));
  // Earth-frame velocity = water-relative velocity (rotated to NED) + current, within 1 % (an
  // identity of the kinematics with ν = ν_r + ν_c) …
  const Eigen::Vector3d water_relative_ned = rotation * relative.head<3>();
  EXPECT_LE((ground_carried - (water_relative_ned + current)).norm(), 0.01 * ground_carried.norm());
  // … and the water-relative motion is that of still water, so ground = still + current.
  EXPECT_LE((relative - still.head<6>()).norm(), 0.01 * still.head<6>().norm());
  EXPECT_LE((ground_carried - (ground_still + current)).norm(), 0.01 * ground_carried.norm());
  EXPECT_GT(ground_carried.norm() - ground_still.norm(), 0.2);  // the current did change it
}

}  // namespace
