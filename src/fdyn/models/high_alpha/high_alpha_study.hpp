#pragma once
//! The high-angle-of-attack study of paper 001 (study type `high_alpha`) and the building blocks
//! it is made of, usable on any `high_alpha_longitudinal` vehicle: level-flight trim, general
//! equilibria at fixed controls, runs with programmed controls, linearization and eigenvalues
//! along a run, the linear perturbed motion (eq. 35), the balance curve mz(alpha) with its
//! equilibria, and the reduced-order indicators along a run.
#include <functional>
#include <memory>
#include <vector>
#include <nlohmann/json.hpp>

#include "fdyn/analysis/linearize.hpp"
#include "fdyn/models/high_alpha/reduced_order.hpp"
#include "fdyn/analysis/trim_solver.hpp"
#include "fdyn/io/history.hpp"
#include "fdyn/sim/integrator.hpp"
#include "fdyn/sim/schedule.hpp"
#include "fdyn/sim/study.hpp"
#include "fdyn/models/high_alpha/high_alpha.hpp"

namespace fdyn::high_alpha {

//! Paper 001's environment: density by eq. (18), gravity by eq. (8) at the initial height H0.
Environment paper_environment(double H0);

struct Equilibrium {
  Vec x;  //!< full state (7)
  Vec u;  //!< inputs (phi, thrust)
  TrimResult trim;
  TrimProblem problem;
};

//! Balanced level flight at speed V and height H: unknowns alpha, phi, thrust; theta = alpha,
//! omega_z = 0, x = x0(alpha); residuals Vdot, alphadot, omega_z-dot.
Equilibrium trim_level_flight(const HighAlphaLongitudinal& veh, const Environment& env, double V, double H,
                              double alpha_guess, double phi_guess, double thrust_guess);
//! Steady (not necessarily level) flight at fixed phi, thrust and (momentary) height H:
//! unknowns V, alpha, theta; omega_z = 0, x = x0(alpha); residuals Vdot, alphadot, omega_z-dot.
Equilibrium trim_equilibrium(const HighAlphaLongitudinal& veh, const Environment& env, double phi, double thrust,
                             double H, double V_guess, double alpha_guess, double theta_guess);

//! Piecewise-linear schedule of (phi [rad], thrust [N]) from breakpoint tables (the open-loop
//! schedule of sim/schedule.hpp). Throws std::invalid_argument for times not increasing.
std::shared_ptr<const InputSchedule> table_schedule(std::vector<double> t, std::vector<double> phi,
                                                    std::vector<double> thrust);

struct Run {
  std::vector<double> t;
  std::vector<Vec> x, u;
  History history;            //!< vehicle outputs, first column t
  IntegrationStats stats;
  std::string stopped;        //!< check_state message when the run stopped early
};
//! Flies a case through the run loop (sim/runner.hpp), a row every dt_out, with the schedule seen
//! continuously by the integrator; ends normally (Run::stopped) where the state leaves the
//! model's range at an output instant.
Run simulate(const HighAlphaLongitudinal& veh, const Environment& env, const Vec& x0,
             const std::shared_ptr<const InputSchedule>& schedule, double t_end, double dt_out,
             const IntegratorSettings& is);
//! The same with the inputs u held constant.
Run simulate(const HighAlphaLongitudinal& veh, const Environment& env, const Vec& x0, const Vec& u, double t_end,
             double dt_out, const IntegratorSettings& is);

//! The states of the 6th-order system of eq. (34): V, alpha, omega_z, theta, x, H.
const std::vector<int>& paper_states();
//! Typical magnitudes for the step rule and mode shares (SI), for the 7 states.
const std::vector<double>& state_scales();
//! A(t) of eq. (34) (6x6) at a state.
LinearModel linearize_paper(const HighAlphaLongitudinal& veh, const Environment& env, const Vec& x, const Vec& u,
                            double relative_step = kCbrtEpsilon, bool with_outputs = false);
//! Eigenvalues of A(t) at every stored point of a run: columns t, Re(l_0..5), Im(l_0..5).
History eigenvalues_along(const HighAlphaLongitudinal& veh, const Environment& env, const Run& run);
//! Reduced-model indicators along a run: t, Y_C, sigma_na, sigma_nk, cubic, closed forms, verdicts.
History indicators_along(const HighAlphaLongitudinal& veh, const Environment& env, const Run& run);

struct BalancePoint {
  double alpha = 0;      //!< [rad]
  double slope = 0;      //!< dmz/dalpha [1/rad]
  bool statically_stable = false;
};
//! mz_st(alpha, phi) from alpha_from to alpha_to, with its zeros (bisection) and their slopes.
History balance_curve(const HighAlphaLongitudinal& veh, double phi, double alpha_from, double alpha_to, double step,
                      std::vector<BalancePoint>& zeros);

//! The linear perturbed motion (eq. 35) after a pitch perturbation dtheta from equilibrium `ref`.
struct LinearComparison {
  History history;                      //!< t, then dX linear (constant A), linear (A along), nonlinear
  std::vector<double> rel_error;        //!< per paper state: max|lin - nl| / max|nl|, constant A
  std::vector<double> rel_error_along;  //!< the same with A(t) along the reference motion
  double worst = 0, worst_along = 0;    //!< max over V, alpha, omega_z, theta, x (H: neutral mode)
};
LinearComparison compare_linear(const HighAlphaLongitudinal& veh, const Environment& env, const Equilibrium& ref,
                                const Mat& A, const Run& reference, double dtheta, double t_end, double dt_out,
                                const IntegratorSettings& is);

//! [m] highest trim height a study accepts (the paper-001 density law, eq. 18, is fitted to 19 km).
inline constexpr double kMaxStudyHeight = 19000.0;

//! A `high_alpha` study file, read and checked in full before anything is computed.
struct StudySpec {
  std::shared_ptr<const HighAlphaLongitudinal> vehicle;
  Environment env;
  IntegratorSettings integrator;
  double dt = 0.05, T = 60.0;          //!< [s] output step, duration of the runs
  double V_B = 0, H_B = 0;             //!< [m/s], [m] trim point B
  double alpha_guess = 0, phi_guess = 0, thrust_guess = 0;  //!< [rad], [rad], [N]
  double C_speed_guess = 0, C_alpha_guess = 0, C_theta_guess = 0;  //!< [m/s], [rad], [rad]
  double perturbed_alpha0 = 0;         //!< [rad]
  double perturbed_speed0 = 0;         //!< [m/s]
  std::vector<double> cobra_t, cobra_phi, cobra_thrust;  //!< [s], [rad] relative to phi_B, [N] (empty: trim)
  double cobra_duration = 0;           //!< [s]
  double linear_duration = 0, delta_theta = 0;  //!< [s], [rad]
  std::vector<double> compare_delta_theta;      //!< [rad]
  double balance_from = 0, balance_to = 0, balance_step = 0;  //!< [rad]
};
//! Reads and checks a study file (InputError naming file, line and field on bad input).
StudySpec read_study_spec(const ConfigNode& root);

//! `fdyn run data/studies/high_alpha.yaml --out DIR`.
nlohmann::json run_study(const ConfigNode& root, OutputDir& out, const StudyContext& ctx);

}  // namespace fdyn::high_alpha
