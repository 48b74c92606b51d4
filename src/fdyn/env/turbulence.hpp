#pragma once
//! Dryden turbulence per MIL-F-8785C (sec. 3.7.2, Figs. 7-9; same forms in MIL-HDBK-1797 with
//! L_v, L_w written as 2 L_v, 2 L_w).
//!
//! Realization: a frozen field flown through at a constant airspeed V, so the three components
//! are time series. They are generated once, at load, on a uniform time grid by the EXACT
//! discrete equivalent of each continuous shaping filter driven by white noise (Ad = e^{A dt},
//! process noise covariance by Van Loan's matrix exponential, initial state drawn from the
//! stationary covariance), so every grid sample has exactly the specified variance and
//! autocorrelation. Between grid points the series is interpolated linearly. The field is then
//! a pure function of t (it does not depend on r_g), as Environment::wind_field requires.
//!
//! Random numbers: std::mt19937_64 (fully specified by the C++ standard) seeded by
//! std::seed_seq{seed, component}; Gaussian numbers by Box-Muller on the engine's raw output
//! (std::normal_distribution is implementation-defined), so a seed gives a bit-identical
//! series on every platform.
#include <cstdint>
#include <vector>

#include "fdyn/math/transfer_function.hpp"
#include "fdyn/io/config.hpp"
#include "fdyn/math/types.hpp"

namespace fdyn {

//! Turbulence intensities [m/s] and scale lengths [m] in the MIL-F-8785C Dryden forms
//!   Phi_u(w) = sigma_u^2 (2 L_u/(pi V)) / (1 + (L_u w/V)^2)
//!   Phi_v(w) = sigma_v^2 (L_v/(pi V)) (1 + 3 (L_v w/V)^2) / (1 + (L_v w/V)^2)^2   (w likewise)
//! (one-sided PSDs in rad/s: sigma^2 = integral over 0..inf). Autocorrelations:
//!   R_u(tau) = sigma_u^2 e^{-V tau/L_u},  R_v(tau) = sigma_v^2 e^{-V tau/L_v} (1 - V tau/(2 L_v)).
struct DrydenParameters {
  double sigma_u = 0.0, sigma_v = 0.0, sigma_w = 0.0;  //!< [m/s]
  double L_u = 1.0, L_v = 1.0, L_w = 1.0;              //!< [m]
};

//! Intensity levels of MIL-F-8785C: light, moderate, severe set the wind at 20 ft (low
//! altitude: W20 = 15, 30, 45 kt) and the high-altitude probability of exceedance (1e-2, 1e-3,
//! 1e-5). A numeric probability of exceedance may be given instead (2e-1 ... 1e-6).
enum class TurbulenceSeverity { light, moderate, severe };

//! MIL-F-8785C Dryden parameters at `altitude` [m] above ground:
//!  - below 1000 ft: L_w = h, L_u = L_v = h/(0.177 + 0.000823 h)^1.2 (h in ft, h >= 10 ft),
//!    sigma_w = 0.1 W20, sigma_u = sigma_v = sigma_w/(0.177 + 0.000823 h)^0.4;
//!  - above 2000 ft: L = 1750 ft, sigma_u = sigma_v = sigma_w from Fig. 7 at the probability of
//!    exceedance;
//!  - between: linear in altitude between the values at 1000 ft and 2000 ft.
DrydenParameters dryden_mil_f_8785c(double altitude, double wind_at_20ft, double probability_of_exceedance);
DrydenParameters dryden_mil_f_8785c(double altitude, TurbulenceSeverity severity);

//! Shaping filters H(s) such that white noise of two-sided intensity 1 (E[n(t)n(t+s)] = delta(s))
//! gives the Dryden PSD: H_u = sigma_u sqrt(2 L_u/V) / (1 + (L_u/V) s),
//! H_v = sigma_v sqrt(L_v/V) (1 + sqrt(3) (L_v/V) s)/(1 + (L_v/V) s)^2.
TransferFunction dryden_filter_u(double sigma, double L, double V);
TransferFunction dryden_filter_vw(double sigma, double L, double V);

//! Analytic one-sided PSD [(m/s)^2/(rad/s)] and autocorrelation [(m/s)^2] (component 0 = u,
//! 1 = v, 2 = w).
double dryden_psd(const DrydenParameters& p, int component, double omega, double V);
double dryden_autocorrelation(const DrydenParameters& p, int component, double lag, double V);

struct TurbulenceSettings {
  DrydenParameters params;
  double airspeed = 50.0;  //!< [m/s] V of the frozen-field transformation (> 0)
  double duration = 600.0; //!< [s] length of the generated series (from `start`)
  double start = 0.0;      //!< [s] time of the first sample; zero turbulence before it
  double dt = 0.02;        //!< [s] grid step (must resolve L/V; checked: dt <= min(L)/V / 5)
  std::uint64_t seed = 1;
  //! Horizontal direction of the longitudinal component u in normal Earth axes (unit vector,
  //! x north, z east). v is horizontal to its right (u x Yg), w is vertical, positive DOWN as
  //! in the specification (so the Earth-axes y component is -w).
  Vec3 u_direction_g = Vec3::UnitX();
};

//! A generated turbulence realization (immutable). operator() is pure: (t) -> wind [m/s] in
//! normal Earth axes. Outside [start, start + duration]: zero before, NumericalError after
//! (generate a long enough series; the scenario loader passes the run duration).
class TurbulenceField {
 public:
  explicit TurbulenceField(const TurbulenceSettings& s);
  Vec3 operator()(double t) const;
  //! Component series on the grid (0 = u, 1 = v, 2 = w), sample k at start + k dt.
  const std::vector<double>& series(int component) const { return comp_[static_cast<std::size_t>(component)]; }
  const TurbulenceSettings& settings() const { return s_; }

 private:
  TurbulenceSettings s_;
  std::vector<double> comp_[3];
  Vec3 e_u_, e_v_, e_w_;  //!< Earth-axes directions of u, v, w
};

//! Samples of a shaping filter driven by continuous white noise (intensity 1), exactly
//! discretized at dt, n samples, stationary from the first sample. Used by TurbulenceField;
//! public for tests.
std::vector<double> sample_shaped_noise(const TransferFunction& H, double dt, std::size_t n, std::uint64_t seed,
                                        std::uint64_t stream);

//! Reads a `turbulence:` block:
//!   {model: dryden, severity: light|moderate|severe | wind_at_20ft: + probability_of_exceedance:,
//!    altitude:, airspeed:, duration:, start:, dt:, seed:, u_direction: [x, 0, z],
//!    sigma: [u, v, w] (override), scale_length: [u, v, w] (override)}
//! Defaults for altitude/airspeed/duration come from the caller (scenario initial state/length).
TurbulenceSettings read_turbulence(const ConfigNode& n, double default_altitude, double default_airspeed,
                                   double default_duration);

}  // namespace fdyn
