#pragma once
//! Linear transfer functions W(s) = num(s)/den(s), their continuous state-space realization
//! and their exact discretization at a controller rate (Tustin with optional prewarping, or
//! zero-order hold via the matrix exponential).
//!
//! A discretized filter is immutable; its state lives outside (a plain `double*` of size
//! `order()`), so one filter object can serve many runs in parallel and a block diagram can
//! keep every filter state in its controller state vector z. `step()` does not allocate.
#include <complex>
#include <string>
#include <vector>

#include "fdyn/math/types.hpp"

namespace fdyn {

//! Maximum filter order handled by the allocation-free step (stack scratch buffer).
inline constexpr int kMaxFilterOrder = 12;

//! W(s) = (b0 s^m + ... + bm) / (a0 s^n + ... + an), coefficients in DESCENDING powers of s
//! (the MATLAB `tf(num, den)` convention). Proper: m <= n, a0 != 0.
struct TransferFunction {
  std::vector<double> num;
  std::vector<double> den;
  //! Throws std::invalid_argument when empty, improper, leading den coefficient zero, non-finite,
  //! or of order > kMaxFilterOrder. Leading zeros of num are dropped.
  void validate() const;
  int order() const;  //!< n = degree of the denominator
  //! Continuous frequency response W(j*omega) (omega in rad/s).
  std::complex<double> response(double omega) const;
  //! Steady-state gain W(0) (infinite for a pure integrator: throws std::domain_error).
  double dc_gain() const;
};

//! Continuous-time state space xdot = A x + B u, y = C x + D u (single input, single output).
struct StateSpace {
  Mat A;  //!< n x n
  Vec B;  //!< n
  Eigen::RowVectorXd C;  //!< 1 x n
  double D = 0.0;
};

//! Controllable canonical realization of a validated transfer function.
StateSpace realize(const TransferFunction& tf);

enum class Discretization { tustin, zoh };

//! x[k+1] = Ad x[k] + Bd u[k], y[k] = Cd x[k] + Dd u[k].
class DiscreteFilter {
 public:
  DiscreteFilter() = default;
  //! Tustin: s = w0/tan(w0 T/2) * (z-1)/(z+1) (prewarp_omega = w0 [rad/s], 0 = plain 2/T);
  //! ZOH: exact for a piecewise-constant input, Ad = e^{A T}, Bd = int_0^T e^{A s} ds B.
  //! Throws std::invalid_argument (bad TF, period <= 0, prewarp >= Nyquist).
  DiscreteFilter(const TransferFunction& tf, double period, Discretization method, double prewarp_omega = 0.0);
  //! From an already discrete realization.
  DiscreteFilter(Mat Ad, Vec Bd, Eigen::RowVectorXd Cd, double Dd, double period);

  int order() const { return static_cast<int>(Bd_.size()); }
  double period() const { return period_; }
  const Mat& Ad() const { return Ad_; }
  const Vec& Bd() const { return Bd_; }
  const Eigen::RowVectorXd& Cd() const { return Cd_; }
  double Dd() const { return Dd_; }
  bool feedthrough() const { return Dd_ != 0.0; }

  //! Output for input u with the current state x (no update).
  double output(const double* x, double u) const;
  //! Advances x (size order()) with input u; returns the output y[k] = Cd x[k] + Dd u[k].
  double step(double u, double* x) const;
  //! Sets x to the steady state for a constant input u (x = (I-Ad)^-1 Bd u). Returns false
  //! (and leaves x = 0) when I - Ad is singular (a pure integrator).
  bool set_steady(double u, double* x) const;
  //! Discrete frequency response H(e^{j omega T}).
  std::complex<double> response(double omega) const;

 private:
  Mat Ad_;
  Vec Bd_;
  Eigen::RowVectorXd Cd_;
  double Dd_ = 0.0;
  double period_ = 0.0;
  Mat steady_;  //!< (I - Ad)^-1 Bd as an n x 1 matrix, empty when singular
};

// ---- standard transfer functions of paper 000 -------------------------------------------

//! Paper 000, eq. (41): actuator 1/(T1 T2 s^2 + T1 s + 1).
TransferFunction actuator_tf(double T1, double T2);
//! Paper 000, eq. (42): Pade approximant of e^{-tau s}, order 1 ((1 - tau s/2)/(1 + tau s/2))
//! or 2 ((1 - tau s/2 + tau^2 s^2/12)/(1 + tau s/2 + tau^2 s^2/12)).
TransferFunction pade_delay_tf(double tau, int order);

}  // namespace fdyn
