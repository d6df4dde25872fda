// Physics oracles for the three benchmark plants (plants/ball_beam/ball_beam.hpp,
// cart_pole.hpp, tora.hpp): each plant's dynamics() against closed forms written here from first
// principles, independent of the header's code:
//   1. the mechanical energy T + V (from the mechanism's geometry) is conserved with no input and
//      no friction (a fixed-step RK4 of this file), grows by the work ∫ u·v dt = u·Δp of a
//      constant input, and the frictions dissipate exactly the power they should;
//   2. the Jacobian at the equilibrium is the textbook's linearization, with its characteristic
//      polynomial and eigenvalues in closed form;
//   3. the Euler–Lagrange equations of the Lagrangian L = T − V (nested dual numbers: exact to
//      rounding) give the header's accelerations.
// Every oracle is also run on a copy of the header's equations with one deliberate error (a
// "mutant": 4/3 → 1 in the cart–pole, J_b dropped from the beam's inertia, …) and must reject it,
// so that each check is shown able to fail. The copies without error equal the headers to
// rounding (MutantCopies.UnmutatedCopiesAreTheHeaders), so each mutant is the header with exactly
// one term wrong.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

#include "afsmc/math/dual.hpp"
#include "plants/ball_beam/ball_beam.hpp"
#include "plants/cart_pole/cart_pole.hpp"
#include "plants/tora/tora.hpp"

namespace {

using afsmc::Dual;
using afsmc::plants::ball_beam::BallBeam;
using afsmc::plants::ball_beam::BallBeamParameters;
using afsmc::plants::cart_pole::CartPole;
using afsmc::plants::cart_pole::CartPoleParameters;
using afsmc::plants::tora::Tora;
using afsmc::plants::tora::ToraParameters;
using State = Eigen::Matrix<double, 4, 1>;
using Matrix4 = Eigen::Matrix<double, 4, 4>;
using Pair = std::array<double, 2>;
// Every plant's state is [q₁, q̇₁, q₂, q̇₂]: generalized coordinates q = (q₁, q₂) at 0 and 2, their
// rates at 1 and 3.
constexpr std::array<int, 2> kPos{0, 2}, kVel{1, 3};

// ---------------------------------------------------------------------------------------------
// The mechanisms: kinetic energy T(q, q̇) and potential V(q) from the geometry, the generalized
// force of the input, and the generalized coordinate the input does its work on. Templated on
// the scalar for the nested duals of the Euler–Lagrange check.

// Ball and beam, as Hauser, Sastry & Kokotović (1992) model it and the header documents: the ball's
// centre on the beam's axis at distance r from the pivot, (r·cos α, r·sin α) (α > 0 lifts +r, so
// the ball rolls toward −r); its kinetic energy ½M|v|² + ½J_b·(ṙ/R)² + ½J_b·α̇², the beam's ½J·α̇²,
// the potential M·g·r·sin α (the beam's centre at the pivot). The exact rolling ball spins at
// α̇ − ṙ/R, whose ½J_b(α̇ − ṙ/R)² has the cross term −J_b·ṙ·α̇/R that Hauser's equations (and the
// header's) leave out, as they leave out the ball's height R above the beam's axis: with
// `exact_spin` the Lagrangian keeps that cross term, which the header must then NOT match
// (BallBeamPhysics.EulerLagrangeIsTheModel: a documented simplification, not an error).
struct BallBeamMechanism {
  BallBeamParameters p;
  bool exact_spin = false;

  template <class T>
  T kinetic(const std::array<T, 2>& q, const std::array<T, 2>& v) const {
    using std::cos, std::sin;
    const T& r = q[0];
    const T& alpha = q[1];
    const T &r_dot = v[0], &alpha_dot = v[1];
    const T vx = r_dot * cos(alpha) - r * alpha_dot * sin(alpha);
    const T vy = r_dot * sin(alpha) + r * alpha_dot * cos(alpha);
    const T roll = r_dot / p.ball_radius;
    const T spin = exact_spin ? T(0.5 * p.ball_inertia) * (alpha_dot - roll) * (alpha_dot - roll)
                              : T(0.5 * p.ball_inertia) * (roll * roll + alpha_dot * alpha_dot);
    return 0.5 * p.ball_mass * (vx * vx + vy * vy) + spin +
           0.5 * p.beam_inertia * alpha_dot * alpha_dot;
  }
  template <class T>
  T potential(const std::array<T, 2>& q) const {
    using std::sin;
    return p.ball_mass * p.gravity * q[0] * sin(q[1]);
  }
  [[nodiscard]] Pair force(double tau) const { return {0.0, tau}; }  // τ turns the beam
  static constexpr int worked = 1;                                   // τ does its work on α
};

// Cart–pole (Barto, Sutton & Anderson 1983; Florian 2007): the cart at x, a uniform pole of mass
// m_p and length 2l hinged on it, its centre at (x + l·sin θ, l·cos θ) (θ from upright, toward +x);
// T = ½m_c·ẋ² + ½m_p·|v_centre|² + ½·(m_p(2l)²/12)·θ̇², V = m_p·g·l·cos θ (the pivot's height 0).
struct CartPoleMechanism {
  CartPoleParameters p;

  template <class T>
  T kinetic(const std::array<T, 2>& q, const std::array<T, 2>& v) const {
    using std::cos, std::sin;
    const double l = p.pole_half_length;
    const T vx = v[0] + l * v[1] * cos(q[1]), vy = -(l * v[1] * sin(q[1]));
    const double centre_inertia = p.pole_mass * (2.0 * l) * (2.0 * l) / 12.0;
    return 0.5 * p.cart_mass * v[0] * v[0] + 0.5 * p.pole_mass * (vx * vx + vy * vy) +
           0.5 * centre_inertia * v[1] * v[1];
  }
  template <class T>
  T potential(const std::array<T, 2>& q) const {
    using std::cos;
    return p.pole_mass * p.gravity * p.pole_half_length * cos(q[1]);
  }
  [[nodiscard]] Pair force(double f) const { return {f, 0.0}; }  // F pushes the cart
  static constexpr int worked = 0;                               // F does its work on x
};

// TORA in Bupp, Bernstein & Coppola's (1998) normalized coordinates. The physical device: a
// platform (mass m_c) on a spring k, a rotor (mass m, inertia I about its axis, centre of mass at
// e from the axis) turned by a torque; the rotor's centre of mass at x + e·sin θ, so
// T = ½(m_c + m)ẋ² + m·e·ẋ·θ̇·cos θ + ½(I + m·e²)θ̇², V = ½k·x². With ξ = x·√((m_c + m)/(I + me²)),
// time scaled by √(k/(m_c + m)) and energies by (I + me²)·k/(m_c + m), this is
// T = ½ξ̇² + ε·ξ̇·θ̇·cos θ + ½θ̇², V = ½ξ², ε = m·e/√((I + me²)(m_c + m)). Horizontal: no gravity.
struct ToraMechanism {
  ToraParameters p;

  template <class T>
  T kinetic(const std::array<T, 2>& q, const std::array<T, 2>& v) const {
    using std::cos;
    return 0.5 * v[0] * v[0] + p.coupling * v[0] * v[1] * cos(q[1]) + 0.5 * v[1] * v[1];
  }
  template <class T>
  T potential(const std::array<T, 2>& q) const {
    return 0.5 * q[0] * q[0];
  }
  [[nodiscard]] Pair force(double u) const { return {0.0, u}; }  // u turns the rotor
  static constexpr int worked = 1;                               // u does its work on θ
};

template <class Mechanism>
double energy(const Mechanism& m, const State& s) {
  const Pair q{s[kPos[0]], s[kPos[1]]}, v{s[kVel[0]], s[kVel[1]]};
  return m.kinetic(q, v) + m.potential(q);
}
// The energy's magnitude for a relative tolerance: T + |V| (V's zero at the pivot / the spring's
// rest).
template <class Mechanism>
double energy_scale(const Mechanism& m, const State& s) {
  const Pair q{s[kPos[0]], s[kPos[1]]}, v{s[kVel[0]], s[kVel[1]]};
  return m.kinetic(q, v) + std::abs(m.potential(q));
}

// dE/dt along q̇ = ṡ, exactly (a dual seeded with ṡ).
template <class Mechanism>
double energy_rate(const Mechanism& m, const State& s, const State& s_dot) {
  using D = Dual<double>;
  const std::array<D, 2> q{D{s[0], s_dot[0]}, D{s[2], s_dot[2]}};
  const std::array<D, 2> v{D{s[1], s_dot[1]}, D{s[3], s_dot[3]}};
  return (m.kinetic(q, v) + m.potential(q)).d;
}

// ---------------------------------------------------------------------------------------------
// Copies of the headers' equations (from their doc comments), each with one optional deliberate
// error: the oracles must reject every mutant they can see.

enum class BallBeamMutant { none, beam_inertia_without_ball, half_coriolis };
State ball_beam_copy(const BallBeamParameters& p, BallBeamMutant m, const State& q, double tau) {
  const double mass = p.ball_mass, g = p.gravity;
  const double r = q[0], r_dot = q[1], alpha = q[2], alpha_dot = q[3];
  const double coriolis = (m == BallBeamMutant::half_coriolis ? 1.0 : 2.0) * mass * r * r_dot;
  const double ball_inertia = m == BallBeamMutant::beam_inertia_without_ball ? 0.0 : p.ball_inertia;
  State d;
  d << r_dot,
      (mass * r * alpha_dot * alpha_dot - mass * g * std::sin(alpha)) /
          (p.ball_inertia / (p.ball_radius * p.ball_radius) + mass),
      alpha_dot,
      (tau - p.pivot_friction * alpha_dot - coriolis * alpha_dot - mass * g * r * std::cos(alpha)) /
          (mass * r * r + p.beam_inertia + ball_inertia);
  return d;
}

enum class CartPoleMutant { none, pole_factor_one, flipped_centripetal };
State cart_pole_copy(const CartPoleParameters& p, CartPoleMutant m, const State& q, double f) {
  const double mp = p.pole_mass, l = p.pole_half_length, total = p.cart_mass + p.pole_mass;
  const double s = std::sin(q[2]), c = std::cos(q[2]);
  const double factor = m == CartPoleMutant::pole_factor_one ? 1.0 : 4.0 / 3.0;
  const double sign = m == CartPoleMutant::flipped_centripetal ? -1.0 : 1.0;
  const double temp = (f + sign * mp * l * q[3] * q[3] * s - p.cart_friction * q[1]) / total;
  const double theta_dd = (p.gravity * s - c * temp) / (l * (factor - mp * c * c / total)) -
                          p.pivot_friction * q[3] / ((4.0 / 3.0) * mp * l * l);
  State d;
  d << q[1], temp - mp * l * theta_dd * c / total, q[3], theta_dd;
  return d;
}

enum class ToraMutant { none, no_determinant, flipped_centrifugal };
State tora_copy(const ToraParameters& p, ToraMutant m, const State& q, double u) {
  const double e = p.coupling, s = std::sin(q[2]), c = std::cos(q[2]);
  const double torque = u - p.rotor_friction * q[3];
  const double sign = m == ToraMutant::flipped_centrifugal ? -1.0 : 1.0;
  const double det = m == ToraMutant::no_determinant ? 1.0 : 1.0 - e * e * c * c;
  // [1, εc; εc, 1]·[ξ̈, θ̈] = [−ξ + εθ̇²s, torque], solved by Cramer's rule.
  const double rhs0 = -q[0] + sign * e * q[3] * q[3] * s;
  State d;
  d << q[1], (rhs0 - e * c * torque) / det, q[3], (torque - e * c * rhs0) / det;
  return d;
}

// ---------------------------------------------------------------------------------------------
// Oracle 1: energy along a fixed-step RK4 trajectory.

template <class F>
State rk4_step(const F& f, const State& x, double u, double h) {
  const State k1 = f(x, u), k2 = f(x + 0.5 * h * k1, u), k3 = f(x + 0.5 * h * k2, u),
              k4 = f(x + h * k3, u);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

struct EnergyRun {
  double worst = 0.0;       // max over the runs of |E − E₀ − u·Δp| / max(T + |V|)
  double shortest = 1e300;  // the shortest time a run stayed in the plant's domain [s]
  double longest = 0.0;     // the longest [s]
};

// Integrates q̇ = f(q, u) from each start, u held, with step h up to `horizon` or until
// `diverged(q)` (the plant's divergence(): the trajectory stays in its domain), and checks the
// energy balance E(t) = E(0) + u·(p(t) − p(0)) at every step (p the coordinate u works on).
template <class Mechanism, class F, class Diverged>
EnergyRun energy_balance(const Mechanism& m, const F& f, const Diverged& diverged,
                         const std::vector<State>& starts, double u, double h, double horizon) {
  EnergyRun run;
  const int p_index = kPos[Mechanism::worked];
  const long steps = std::lround(horizon / h);
  for (const State& start : starts) {
    EXPECT_EQ(diverged(start), nullptr) << "a start outside the plant's domain";
    State x = start;
    const double e0 = energy(m, x), p0 = x[p_index];
    double scale = energy_scale(m, x), drift = 0.0;
    long k = 0;
    for (; k < steps; ++k) {
      const State next = rk4_step(f, x, u, h);
      if (diverged(next) != nullptr) break;
      x = next;
      scale = std::max(scale, energy_scale(m, x));
      drift = std::max(drift, std::abs(energy(m, x) - e0 - u * (x[p_index] - p0)));
    }
    run.worst = std::max(run.worst, drift / scale);
    run.shortest = std::min(run.shortest, static_cast<double>(k) * h);
    run.longest = std::max(run.longest, static_cast<double>(k) * h);
  }
  return run;
}

// n seeded random states in the box ±half_widths around the centre.
std::vector<State> random_states(unsigned seed, int n, const State& half_widths,
                                 const State& centre = State::Zero()) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<State> out;
  for (int i = 0; i < n; ++i) {
    State s;
    for (int j = 0; j < 4; ++j)
      s[j] = centre[j] + half_widths[j] * unit(rng);
    out.push_back(s);
  }
  return out;
}

// RK4's local error is O(h⁵), its energy error after t ≈ t·ω⁵·h⁴·C with C ≲ 1/100: at h = 1e-3,
// the ball and beam's and the cart–pole's runs (t ≤ 2 s before they leave their domain, rates
// ω ≲ 6/s) and TORA's (t = 10, ω ≲ 3) give ≲ 2e-10 of the energy (measured ≤ 9e-12). 1e-9 leaves
// margin for the rounding of 10⁴ steps and sits four orders below the smallest mutant's error
// (J_b left out of the beam's inertia: 1.6e-5).
constexpr double kStep = 1e-3, kHorizon = 10.0, kEnergyTolerance = 1e-9;
// The mutants break the balance within the first second: their runs stop there (the test stays
// fast under the sanitizers).
constexpr double kMutantHorizon = 1.0;

// ---------------------------------------------------------------------------------------------
// Oracle 2: the Jacobian at the equilibrium by central differences, and its characteristic
// polynomial (Faddeev–LeVerrier: λ⁴ + c₃λ³ + c₂λ² + c₁λ + c₀, returned as {c₀, c₁, c₂, c₃}).

template <class F>
std::pair<Matrix4, State> jacobian(const F& f, const State& q0, double u0) {
  // Central differences: truncation h²·f'''/6 ≈ 1e-12·O(10²), rounding ε·|f|/h ≪ that at an
  // equilibrium (f ≈ 0).
  const double h = 1e-6;
  Matrix4 a;
  for (int j = 0; j < 4; ++j) {
    State dq = State::Zero();
    dq[j] = h;
    a.col(j) = (f(q0 + dq, u0) - f(q0 - dq, u0)) / (2.0 * h);
  }
  const State b = (f(q0, u0 + h) - f(q0, u0 - h)) / (2.0 * h);
  return {a, b};
}

std::array<double, 4> characteristic_polynomial(const Matrix4& a) {
  std::array<double, 5> c{};  // c[k] multiplies λ^k
  c[4] = 1.0;
  Matrix4 m = Matrix4::Zero();
  for (int k = 1; k <= 4; ++k) {
    m = a * m + c[5 - k] * Matrix4::Identity();
    c[4 - k] = -(a * m).trace() / k;
  }
  return {c[0], c[1], c[2], c[3]};
}

// Every closed-form eigenvalue λ is a root of the Jacobian's own characteristic polynomial p:
// |p(λ)| relative to Σ|c_k|·|λ|^k below tol (Faddeev–LeVerrier; no eigen solver, whose templates
// cost a minute of compile time under the sanitizers).
void expect_eigenvalues(const Matrix4& a, const std::vector<std::complex<double>>& expected,
                        double tol) {
  const std::array<double, 4> c = characteristic_polynomial(a);
  for (const std::complex<double>& lambda : expected) {
    std::complex<double> p = std::pow(lambda, 4), power = 1.0;
    double scale = std::pow(std::abs(lambda), 4);
    for (int k = 0; k < 4; ++k) {
      p += c[static_cast<std::size_t>(k)] * power;
      scale += std::abs(c[static_cast<std::size_t>(k)]) * std::abs(power);
      power *= lambda;
    }
    EXPECT_LT(std::abs(p) / std::max(scale, 1e-300), tol) << "eigenvalue " << lambda;
  }
}

// max_ij |A_ij − A*_ij| / (1 + |A*_ij|) over A and B.
double linearization_error(const std::pair<Matrix4, State>& ab, const Matrix4& a, const State& b) {
  const auto rel = [](double x, double y) { return std::abs(x - y) / (1.0 + std::abs(y)); };
  double worst = 0.0;
  for (int i = 0; i < 4; ++i) {
    worst = std::max(worst, rel(ab.second[i], b[i]));
    for (int j = 0; j < 4; ++j)
      worst = std::max(worst, rel(ab.first(i, j), a(i, j)));
  }
  return worst;
}

// The finite differences are good to ≈ 1e-11 (measured ≤ 4e-12); 1e-8 relative leaves margin and
// rejects the smallest mutant here by four orders (J_b left out of the beam's inertia: 1e-4
// relative in 1/(J + J_b)).
constexpr double kLinearTolerance = 1e-8;

// ---------------------------------------------------------------------------------------------
// Oracle 3: the Euler–Lagrange equations d/dt ∂L/∂q̇ − ∂L/∂q = Q, i.e.
//   M(q)·q̈ = Q − (∂²L/∂q̇∂q)·q̇ + ∂L/∂q,   M = ∂²L/∂q̇²,
// every derivative by nested duals (exact to rounding), q̈ solved from the 2×2 system.

template <class Mechanism>
Pair euler_lagrange_accelerations(const Mechanism& m, const State& s, const Pair& force) {
  using D1 = Dual<double>;
  using D2 = Dual<D1>;
  const auto lagrangian = [&](const std::array<D2, 2>& q, const std::array<D2, 2>& v) {
    return m.kinetic(q, v) - m.potential(q);
  };
  const Pair q0{s[kPos[0]], s[kPos[1]]}, v0{s[kVel[0]], s[kVel[1]]};
  Eigen::Matrix2d mass;
  Eigen::Vector2d rhs;
  for (int i = 0; i < 2; ++i) {
    // ∂²L/∂q̇ᵢ∂q̇ⱼ: the outer dual seeded along q̇ᵢ, the inner along q̇ⱼ.
    for (int j = 0; j < 2; ++j) {
      std::array<D2, 2> q{}, v{};
      for (int k = 0; k < 2; ++k) {
        q[k] = D2{D1{q0[k], 0.0}, D1{0.0, 0.0}};
        v[k] = D2{D1{v0[k], k == j ? 1.0 : 0.0}, D1{k == i ? 1.0 : 0.0, 0.0}};
      }
      mass(i, j) = lagrangian(q, v).d.d;
    }
    // (∂²L/∂q̇ᵢ∂q)·q̇: the outer dual along q̇ᵢ, the inner along (δq, δq̇) = (q̇, 0); and ∂L/∂qᵢ.
    std::array<D2, 2> q{}, v{};
    for (int k = 0; k < 2; ++k) {
      q[k] = D2{D1{q0[k], v0[k]}, D1{0.0, 0.0}};
      v[k] = D2{D1{v0[k], 0.0}, D1{k == i ? 1.0 : 0.0, 0.0}};
    }
    const double mixed = lagrangian(q, v).d.d;
    for (int k = 0; k < 2; ++k) {
      q[k] = D2{D1{q0[k], 0.0}, D1{k == i ? 1.0 : 0.0, 0.0}};
      v[k] = D2{D1{v0[k], 0.0}, D1{0.0, 0.0}};
    }
    const double dl_dq = lagrangian(q, v).d.v;
    rhs[i] = force[i] - mixed + dl_dq;
  }
  const Eigen::Vector2d acc = mass.inverse() * rhs;  // M is 2×2, positive definite
  return {acc[0], acc[1]};
}

// max over the states of |q̈ − q̈_EL| / (1 + |q̈_EL|), and q̇ rows that are not the rates.
template <class Mechanism, class F>
double euler_lagrange_error(const Mechanism& m, const F& f, const std::vector<State>& states,
                            const std::vector<double>& inputs) {
  double worst = 0.0;
  for (std::size_t n = 0; n < states.size(); ++n) {
    const State& s = states[n];
    const State d = f(s, inputs[n]);
    const Pair acc = euler_lagrange_accelerations(m, s, m.force(inputs[n]));
    for (int k = 0; k < 2; ++k) {
      worst = std::max(worst, std::abs(d[kVel[k]] - acc[k]) / (1.0 + std::abs(acc[k])));
      worst = std::max(worst, std::abs(d[kPos[k]] - s[kVel[k]]));
    }
  }
  return worst;
}

std::vector<double> random_inputs(unsigned seed, int n, double limit) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> out;
  for (int i = 0; i < n; ++i)
    out.push_back(limit * unit(rng));
  return out;
}

// The duals are exact: what remains is the rounding of evaluating L and of a 2×2 solve with
// condition ≲ 10² (the cart–pole's M against (4/3)m_p·l²), measured ≤ 1e-15; 1e-10 relative
// leaves margin for other compilers and still sits 10³ below the smallest mutant (1e-4).
constexpr double kLagrangeTolerance = 1e-10;
constexpr int kLagrangeStates = 40;

// ---------------------------------------------------------------------------------------------
// The parameter sets: the defaults the scenarios ship (scenarios/ball-beam.toml, cart-pole.toml,
// tora.toml set every physical key to the struct's default) and one set far from them.

std::vector<BallBeamParameters> ball_beam_sets() {
  BallBeamParameters other;
  other.ball_mass = 0.13;
  other.ball_radius = 0.02;
  other.ball_inertia = 3.5e-5;  // ≈ (2/3)·M·R², a hollow ball: J_b ≠ 0.4·M·R² on purpose
  other.beam_inertia = 0.035;
  other.gravity = 9.79;
  return {BallBeamParameters{}, other};
}
std::vector<CartPoleParameters> cart_pole_sets() {
  CartPoleParameters other;
  other.cart_mass = 0.7;
  other.pole_mass = 0.35;
  other.pole_half_length = 0.8;
  other.gravity = 9.81;
  return {CartPoleParameters{}, other};
}
std::vector<ToraParameters> tora_sets() {
  ToraParameters other;
  other.coupling = 0.45;
  return {ToraParameters{}, other};
}

template <class Plant>
auto header_dynamics(const Plant& plant) {
  return [&plant](const State& q, double u) -> State { return plant.dynamics(q, u); };
}
template <class Plant>
auto header_divergence(const Plant& plant) {
  return [&plant](const State& q) { return plant.divergence(q); };
}

// The start states of the energy runs: seeded, ≥ 5 a plant, in the domain.
// Ball and beam: with no torque the beam falls toward the ball and the ball rolls off after 0.4
// to 1.8 s (the linearization's real poles ±(B·g·M·g/(J + J_b))^¼ ≈ ±3.6/s): the runs end there.
std::vector<State> ball_beam_starts() {
  State w;
  w << 0.2, 0.3, 0.15, 0.5;
  return random_states(11, 6, w);
}
// Cart–pole: the pole falls (its pole +√(g/(l(4/3 − m_p/M))) ≈ 4/s) and the runs end when it
// passes the horizontal (divergence() beyond 90°), after 0.5 to 1.5 s.
std::vector<State> cart_pole_starts() {
  State w;
  w << 1.0, 0.5, 0.2, 0.5;
  return random_states(12, 6, w);
}
// TORA: bounded (a platform on a spring); all 10 s (≈ 1.6 periods) in the domain, the rotor's
// angle over whole turns.
std::vector<State> tora_starts() {
  State w;
  w << 1.5, 1.0, 3.0, 2.0;
  return random_states(13, 6, w);
}

template <class Plant, class Mechanism, class F>
EnergyRun energy_check(const Plant& plant, const Mechanism& m, const F& f,
                       const std::vector<State>& starts, double u, double horizon = kHorizon) {
  return energy_balance(m, f, header_divergence(plant), starts, u, kStep, horizon);
}

// ---------------------------------------------------------------------------------------------

TEST(MutantCopies, UnmutatedCopiesAreTheHeaders) {
  // The copies below the oracles' mutants are the headers' equations, with friction: each mutant
  // is then the header with exactly one term wrong.
  State w;
  w << 0.5, 1.0, 1.2, 3.0;
  const std::vector<State> states = random_states(1, 50, w);
  const std::vector<double> inputs = random_inputs(2, 50, 2.0);
  BallBeamParameters bb;
  bb.pivot_friction = 0.05;
  CartPoleParameters cp;
  cp.cart_friction = 1.0;
  cp.pivot_friction = 0.02;
  ToraParameters to;
  to.rotor_friction = 0.05;
  const BallBeam ball_beam(bb);
  const CartPole cart_pole(cp);
  const Tora tora(to);
  for (std::size_t n = 0; n < states.size(); ++n) {
    const State& s = states[n];
    const double u = inputs[n];
    EXPECT_LT((ball_beam.dynamics(s, u) - ball_beam_copy(bb, BallBeamMutant::none, s, u)).norm(),
              1e-12);
    EXPECT_LT((cart_pole.dynamics(s, u) - cart_pole_copy(cp, CartPoleMutant::none, s, u)).norm(),
              1e-12);
    EXPECT_LT((tora.dynamics(s, u) - tora_copy(to, ToraMutant::none, s, u)).norm(), 1e-12);
  }
}

// ----- 1. Energy ----------------------------------------------------------------------------

TEST(BallBeamPhysics, EnergyIsConservedWithoutTorqueOrFriction) {
  for (const BallBeamParameters& p : ball_beam_sets()) {
    const BallBeam plant(p);
    const BallBeamMechanism m{p};
    const EnergyRun run = energy_check(plant, m, header_dynamics(plant), ball_beam_starts(), 0.0);
    EXPECT_LT(run.worst, kEnergyTolerance);
    EXPECT_GT(run.shortest, 0.3);  // each run long enough to mean something
    for (const BallBeamMutant mutant :
         {BallBeamMutant::beam_inertia_without_ball, BallBeamMutant::half_coriolis}) {
      const auto f = [&](const State& q, double u) { return ball_beam_copy(p, mutant, q, u); };
      EXPECT_GT(energy_check(plant, m, f, ball_beam_starts(), 0.0, kMutantHorizon).worst,
                1e3 * kEnergyTolerance)
          << "mutant " << static_cast<int>(mutant);
    }
  }
}

TEST(CartPolePhysics, EnergyIsConservedWithoutForceOrFriction) {
  for (const CartPoleParameters& p : cart_pole_sets()) {
    const CartPole plant(p);
    const CartPoleMechanism m{p};
    const EnergyRun run = energy_check(plant, m, header_dynamics(plant), cart_pole_starts(), 0.0);
    EXPECT_LT(run.worst, kEnergyTolerance);
    EXPECT_GT(run.shortest, 0.3);
    for (const CartPoleMutant mutant :
         {CartPoleMutant::pole_factor_one, CartPoleMutant::flipped_centripetal}) {
      const auto f = [&](const State& q, double u) { return cart_pole_copy(p, mutant, q, u); };
      EXPECT_GT(energy_check(plant, m, f, cart_pole_starts(), 0.0, kMutantHorizon).worst,
                1e3 * kEnergyTolerance)
          << "mutant " << static_cast<int>(mutant);
    }
  }
}

TEST(ToraPhysics, EnergyIsConservedWithoutTorqueOrFriction) {
  for (const ToraParameters& p : tora_sets()) {
    const Tora plant(p);
    const ToraMechanism m{p};
    const EnergyRun run = energy_check(plant, m, header_dynamics(plant), tora_starts(), 0.0);
    EXPECT_LT(run.worst, kEnergyTolerance);
    EXPECT_DOUBLE_EQ(run.shortest, kHorizon);  // never at the stops
    for (const ToraMutant mutant : {ToraMutant::no_determinant, ToraMutant::flipped_centrifugal}) {
      const auto f = [&](const State& q, double u) { return tora_copy(p, mutant, q, u); };
      EXPECT_GT(energy_check(plant, m, f, tora_starts(), 0.0, kMutantHorizon).worst,
                1e3 * kEnergyTolerance)
          << "mutant " << static_cast<int>(mutant);
    }
  }
}

// dE/dt = u·v with u held: E(t) − E(0) = u·(p(t) − p(0)), p the coordinate u works on. The
// mutants are caught here too (they break the balance, input or not); a wrong input gain is
// caught as well: the header's torque doubled.
TEST(BallBeamPhysics, EnergyGainsTheWorkOfAConstantTorque) {
  const std::vector<BallBeamParameters> sets = ball_beam_sets();
  const std::array<double, 2> torques{0.15, -0.4};  // one a parameter set
  for (std::size_t n = 0; n < sets.size(); ++n) {
    const BallBeamParameters& p = sets[n];
    const BallBeam plant(p);
    const BallBeamMechanism m{p};
    const double tau = torques.at(n);
    const EnergyRun run = energy_check(plant, m, header_dynamics(plant), ball_beam_starts(), tau);
    EXPECT_LT(run.worst, kEnergyTolerance) << "tau " << tau;
    EXPECT_GT(run.shortest, 0.2);
    const auto doubled = [&](const State& q, double u) { return plant.dynamics(q, 2.0 * u); };
    EXPECT_GT(energy_check(plant, m, doubled, ball_beam_starts(), tau, kMutantHorizon).worst,
              1e3 * kEnergyTolerance);
  }
}

TEST(CartPolePhysics, EnergyGainsTheWorkOfAConstantForce) {
  const std::vector<CartPoleParameters> sets = cart_pole_sets();
  const std::array<double, 2> forces{2.0, -5.0};
  for (std::size_t n = 0; n < sets.size(); ++n) {
    const CartPoleParameters& p = sets[n];
    const CartPole plant(p);
    const CartPoleMechanism m{p};
    const double force = forces.at(n);
    const EnergyRun run = energy_check(plant, m, header_dynamics(plant), cart_pole_starts(), force);
    EXPECT_LT(run.worst, kEnergyTolerance) << "F " << force;
    EXPECT_GT(run.shortest, 0.2);
    const auto doubled = [&](const State& q, double u) { return plant.dynamics(q, 2.0 * u); };
    EXPECT_GT(energy_check(plant, m, doubled, cart_pole_starts(), force, kMutantHorizon).worst,
              1e3 * kEnergyTolerance);
  }
}

TEST(ToraPhysics, EnergyGainsTheWorkOfAConstantTorque) {
  const std::vector<ToraParameters> sets = tora_sets();
  const std::array<double, 2> torques{0.2, -0.5};
  for (std::size_t n = 0; n < sets.size(); ++n) {
    const ToraParameters& p = sets[n];
    const Tora plant(p);
    const ToraMechanism m{p};
    const double u = torques.at(n);
    const EnergyRun run = energy_check(plant, m, header_dynamics(plant), tora_starts(), u);
    EXPECT_LT(run.worst, kEnergyTolerance) << "u " << u;
    EXPECT_DOUBLE_EQ(run.shortest, kHorizon);
    const auto doubled = [&](const State& q, double v) { return plant.dynamics(q, 2.0 * v); };
    EXPECT_GT(energy_check(plant, m, doubled, tora_starts(), u, kMutantHorizon).worst,
              1e3 * kEnergyTolerance);
  }
}

// With the frictions on, dE/dt (exact, along dynamics()) is the input's power less the friction's.
// Ball and beam, TORA: b·(rate)², the friction torque times the rate. Cart–pole: μ_c·ẋ², and for
// the pivot the header's documented simplification (θ̈ gets −μ_p·θ̇ over the pole's inertia about
// the pivot, (4/3)m_p l², carried into ẍ through θ̈): the generalized force that produces is
// M(q)·δq̈ = (0, −μ_p·θ̇·(1 − 3m_p·cos²θ/(4M))), so the pivot dissipates μ_p·θ̇²·(1 − 3m_p cos²θ/(4M))
// — up to 3m_p/(4M) (6.8 % at the defaults) less than the μ_p·θ̇² of Barto's coupled form. Still
// a dissipation, and flown by no shipped scenario (cart-pole-model-error sets μ_c only).
TEST(BenchmarkPhysics, FrictionsDissipateTheirPower) {
  State w;
  w << 0.4, 1.5, 1.2, 4.0;
  const std::vector<State> states = random_states(21, kLagrangeStates, w);
  const std::vector<double> inputs = random_inputs(22, kLagrangeStates, 1.0);
  const auto rel = [](double x, double y, double scale) { return std::abs(x - y) / scale; };
  double worst = 0.0, barto = 0.0;
  for (BallBeamParameters p : ball_beam_sets()) {
    p.pivot_friction = 0.05;
    const BallBeam plant(p);
    const BallBeamMechanism m{p};
    for (std::size_t n = 0; n < states.size(); ++n) {
      const State& s = states[n];
      const double tau = 2.0 * inputs[n];
      const double input = tau * s[3], loss = p.pivot_friction * s[3] * s[3];
      worst = std::max(worst, rel(energy_rate(m, s, plant.dynamics(s, tau)), input - loss,
                                  std::abs(input) + loss + 1e-3));
    }
  }
  for (CartPoleParameters p : cart_pole_sets()) {
    p.cart_friction = 1.0;
    p.pivot_friction = 0.02;
    const CartPole plant(p);
    const CartPoleMechanism m{p};
    const double total = p.cart_mass + p.pole_mass;
    for (std::size_t n = 0; n < states.size(); ++n) {
      const State& s = states[n];
      const double f = 10.0 * inputs[n], c = std::cos(s[2]);
      const double input = f * s[1];
      const double loss =
          p.cart_friction * s[1] * s[1] +
          p.pivot_friction * s[3] * s[3] * (1.0 - 3.0 * p.pole_mass * c * c / (4.0 * total));
      const double rate = energy_rate(m, s, plant.dynamics(s, f));
      worst = std::max(worst, rel(rate, input - loss, std::abs(input) + loss + 1e-3));
      const double barto_loss = p.cart_friction * s[1] * s[1] + p.pivot_friction * s[3] * s[3];
      barto = std::max(barto, rel(rate, input - barto_loss, std::abs(input) + barto_loss + 1e-3));
    }
  }
  // The oracle tells the two pivot models apart: the header's is not Barto's coupled form.
  EXPECT_GT(barto, 1e-4);
  for (ToraParameters p : tora_sets()) {
    p.rotor_friction = 0.05;
    const Tora plant(p);
    const ToraMechanism m{p};
    for (std::size_t n = 0; n < states.size(); ++n) {
      const State& s = states[n];
      const double u = inputs[n];
      const double input = u * s[3], loss = p.rotor_friction * s[3] * s[3];
      worst = std::max(worst, rel(energy_rate(m, s, plant.dynamics(s, u)), input - loss,
                                  std::abs(input) + loss + 1e-3));
    }
  }
  EXPECT_LT(worst, 1e-12);  // one dual evaluation: rounding only
}

// ----- 2. Linearization ---------------------------------------------------------------------

// Hauser, Sastry & Kokotović (1992), their equations linearized at the origin (r, ṙ, α, α̇) = 0,
// τ = 0, with B = M/(M + J_b/R²):
//   r̈ = −B·g·α,   (J + J_b)·α̈ = τ − M·g·r,
// so λ⁴ = B·g·M·g/(J + J_b): the poles ±ω, ±iω with ω = (B·g·M·g/(J + J_b))^¼ (≈ 3.6/s).
TEST(BallBeamPhysics, LinearizationIsHausersAtTheOrigin) {
  for (const BallBeamParameters& p : ball_beam_sets()) {
    const BallBeam plant(p);
    const double b = p.ball_mass / (p.ball_mass + p.ball_inertia / (p.ball_radius * p.ball_radius));
    const double i0 = p.beam_inertia + p.ball_inertia, g = p.gravity;
    Matrix4 a;
    a << 0, 1, 0, 0,      //
        0, 0, -b * g, 0,  //
        0, 0, 0, 1,       //
        -p.ball_mass * g / i0, 0, 0, 0;
    State bu;
    bu << 0, 0, 0, 1.0 / i0;
    const auto ab = jacobian(header_dynamics(plant), State::Zero(), 0.0);
    EXPECT_LT(linearization_error(ab, a, bu), kLinearTolerance);
    const std::array<double, 4> c = characteristic_polynomial(ab.first);
    const double c0 = -b * g * p.ball_mass * g / i0;  // λ⁴ + c₀
    EXPECT_NEAR(c[0], c0, kLinearTolerance * std::abs(c0));
    EXPECT_NEAR(c[1], 0.0, kLinearTolerance);
    EXPECT_NEAR(c[2], 0.0, kLinearTolerance);
    EXPECT_NEAR(c[3], 0.0, kLinearTolerance);
    const double w = std::pow(-c0, 0.25);
    expect_eigenvalues(ab.first, {{w, 0}, {-w, 0}, {0, w}, {0, -w}}, 1e-6);
    // The Coriolis mutant is invisible at rest (second order in the rates); J_b's is not.
    const auto f = [&](const State& q, double u) {
      return ball_beam_copy(p, BallBeamMutant::beam_inertia_without_ball, q, u);
    };
    EXPECT_GT(linearization_error(jacobian(f, State::Zero(), 0.0), a, bu), 1e2 * kLinearTolerance);
  }
}

// Barto, Sutton & Anderson (1983) / Florian (2007), frictionless, linearized upright (θ = 0):
// with M = m_c + m_p and D = 4/3 − m_p/M,
//   θ̈ = (g·θ − F/M)/(l·D),   ẍ = F/M − m_p·l·θ̈/M = −(m_p·g/(M·D))·θ + (4/3)/(M·D)·F,
// characteristic polynomial λ²·(λ² − g/(l·D)): a double pole at 0 (the cart's position and
// speed), and the pole's ±√(g/(l·(4/3 − m_p/M))) (≈ ±3.97/s at the defaults).
TEST(CartPolePhysics, LinearizationIsBartosUpright) {
  for (const CartPoleParameters& p : cart_pole_sets()) {
    const CartPole plant(p);
    const double total = p.cart_mass + p.pole_mass, d = 4.0 / 3.0 - p.pole_mass / total;
    const double l = p.pole_half_length, g = p.gravity;
    Matrix4 a;
    a << 0, 1, 0, 0,                              //
        0, 0, -p.pole_mass * g / (total * d), 0,  //
        0, 0, 0, 1,                               //
        0, 0, g / (l * d), 0;
    State bu;
    bu << 0, (4.0 / 3.0) / (total * d), 0, -1.0 / (total * l * d);
    const auto ab = jacobian(header_dynamics(plant), State::Zero(), 0.0);
    EXPECT_LT(linearization_error(ab, a, bu), kLinearTolerance);
    const std::array<double, 4> c = characteristic_polynomial(ab.first);
    EXPECT_NEAR(c[0], 0.0, kLinearTolerance);
    EXPECT_NEAR(c[1], 0.0, kLinearTolerance);
    EXPECT_NEAR(c[2], -g / (l * d), kLinearTolerance * g / (l * d));
    EXPECT_NEAR(c[3], 0.0, kLinearTolerance);
    const double unstable = std::sqrt(g / (l * (4.0 / 3.0 - p.pole_mass / total)));
    expect_eigenvalues(ab.first, {{unstable, 0}, {-unstable, 0}, {0, 0}, {0, 0}}, 1e-6);
    const auto f = [&](const State& q, double u) {
      return cart_pole_copy(p, CartPoleMutant::pole_factor_one, q, u);
    };
    EXPECT_GT(linearization_error(jacobian(f, State::Zero(), 0.0), a, bu), 1e2 * kLinearTolerance);
  }
}

// Bupp, Bernstein & Coppola (1998), normalized, linearized at rest (ξ, ξ̇, θ, θ̇) = 0: with
// cos θ = 1, [1, ε; ε, 1]·[ξ̈, θ̈] = [−ξ, u], so
//   ξ̈ = (−ξ − ε·u)/(1 − ε²),   θ̈ = (ε·ξ + u)/(1 − ε²),
// characteristic polynomial λ²·(λ² + 1/(1 − ε²)): the rotor's double pole at 0 and the
// platform's undamped oscillation ±i/√(1 − ε²) (the spring stiffened by the rotor's reaction).
TEST(ToraPhysics, LinearizationIsBuppsAtRest) {
  for (const ToraParameters& p : tora_sets()) {
    const Tora plant(p);
    const double e = p.coupling, k = 1.0 / (1.0 - e * e);
    Matrix4 a;
    a << 0, 1, 0, 0,  //
        -k, 0, 0, 0,  //
        0, 0, 0, 1,   //
        e * k, 0, 0, 0;
    State bu;
    bu << 0, -e * k, 0, k;
    const auto ab = jacobian(header_dynamics(plant), State::Zero(), 0.0);
    EXPECT_LT(linearization_error(ab, a, bu), kLinearTolerance);
    const std::array<double, 4> c = characteristic_polynomial(ab.first);
    EXPECT_NEAR(c[0], 0.0, kLinearTolerance);
    EXPECT_NEAR(c[1], 0.0, kLinearTolerance);
    EXPECT_NEAR(c[2], k, kLinearTolerance * k);
    EXPECT_NEAR(c[3], 0.0, kLinearTolerance);
    const double w = std::sqrt(k);
    expect_eigenvalues(ab.first, {{0, w}, {0, -w}, {0, 0}, {0, 0}}, 1e-6);
    const auto f = [&](const State& q, double u) {
      return tora_copy(p, ToraMutant::no_determinant, q, u);
    };
    EXPECT_GT(linearization_error(jacobian(f, State::Zero(), 0.0), a, bu), 1e2 * kLinearTolerance);
  }
}

// ----- 3. Euler–Lagrange --------------------------------------------------------------------

// Hauser's Lagrangian gives the header's accelerations at random states and torques over the
// beam (|r| ≤ 0.5 m, |α| ≤ 80°); the exact rolling spin's Lagrangian does not (the cross term
// J_b·ṙ·α̇/R, relative 1e-3 to 1e-2 here): the header's model is Hauser's, as it documents.
TEST(BallBeamPhysics, EulerLagrangeIsTheModel) {
  State w;
  w << 0.5, 1.0, afsmc::deg2rad(80.0), 3.0;
  const std::vector<State> states = random_states(31, kLagrangeStates, w);
  const std::vector<double> inputs = random_inputs(32, kLagrangeStates, 2.2);
  for (const BallBeamParameters& p : ball_beam_sets()) {
    const BallBeam plant(p);
    const BallBeamMechanism m{p};
    EXPECT_LT(euler_lagrange_error(m, header_dynamics(plant), states, inputs), kLagrangeTolerance);
    for (const BallBeamMutant mutant :
         {BallBeamMutant::beam_inertia_without_ball, BallBeamMutant::half_coriolis}) {
      const auto f = [&](const State& q, double u) { return ball_beam_copy(p, mutant, q, u); };
      EXPECT_GT(euler_lagrange_error(m, f, states, inputs), 1e3 * kLagrangeTolerance);
    }
    const BallBeamMechanism exact{p, true};
    EXPECT_GT(euler_lagrange_error(exact, header_dynamics(plant), states, inputs), 1e-4);
  }
}

TEST(CartPolePhysics, EulerLagrangeIsTheModel) {
  State w;
  w << 2.4, 3.0, afsmc::deg2rad(90.0), 5.0;
  const std::vector<State> states = random_states(33, kLagrangeStates, w);
  const std::vector<double> inputs = random_inputs(34, kLagrangeStates, 10.0);
  for (const CartPoleParameters& p : cart_pole_sets()) {
    const CartPole plant(p);
    const CartPoleMechanism m{p};
    EXPECT_LT(euler_lagrange_error(m, header_dynamics(plant), states, inputs), kLagrangeTolerance);
    for (const CartPoleMutant mutant :
         {CartPoleMutant::pole_factor_one, CartPoleMutant::flipped_centripetal}) {
      const auto f = [&](const State& q, double u) { return cart_pole_copy(p, mutant, q, u); };
      EXPECT_GT(euler_lagrange_error(m, f, states, inputs), 1e3 * kLagrangeTolerance);
    }
  }
}

TEST(ToraPhysics, EulerLagrangeIsTheModel) {
  State w;
  w << 5.0, 3.0, std::numbers::pi, 5.0;
  const std::vector<State> states = random_states(35, kLagrangeStates, w);
  const std::vector<double> inputs = random_inputs(36, kLagrangeStates, 1.0);
  for (const ToraParameters& p : tora_sets()) {
    const Tora plant(p);
    const ToraMechanism m{p};
    EXPECT_LT(euler_lagrange_error(m, header_dynamics(plant), states, inputs), kLagrangeTolerance);
    for (const ToraMutant mutant : {ToraMutant::no_determinant, ToraMutant::flipped_centrifugal}) {
      const auto f = [&](const State& q, double u) { return tora_copy(p, mutant, q, u); };
      EXPECT_GT(euler_lagrange_error(m, f, states, inputs), 1e3 * kLagrangeTolerance);
    }
  }
}

}  // namespace
