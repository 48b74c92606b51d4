#pragma once
//! Trim / equilibrium solver: finds unknowns z (within bounds) with residual r(z) = 0 by
//! Levenberg-Marquardt (Marquardt's diagonal scaling) with a backtracking line search on
//! |r|^2 and projection onto the bounds. Works for any residual function, e.g. chosen state
//! derivatives of a Vehicle as functions of chosen states and inputs.
#include <atomic>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fdyn/math/types.hpp"

namespace fdyn {

struct TrimUnknown {
  std::string name;
  double initial = 0.0;
  double lower = -1e300;
  double upper = 1e300;
  double scale = 1.0;  //!< typical magnitude (the solver works in z / scale)
  // lower == upper fixes the unknown at that value (it is then never reported as a bound).
};

struct TrimProblem {
  std::vector<TrimUnknown> unknowns;
  std::vector<std::string> residual_names;  //!< size m
  std::vector<double> residual_scale;       //!< residual i is divided by this (empty = 1)
  std::function<void(const Vec& z, Vec& r)> residual;
};

//! One solver iteration, for tracing (`fdyn trim --trace`).
struct TrimIterate {
  int iteration = 0;           //!< 0 = initial point
  double residual_norm = 0.0;  //!< scaled
  double lambda = 0.0;         //!< LM damping used for the accepted step
  double step_norm = 0.0;      //!< scaled step taken (0 at iteration 0)
  double step_fraction = 1.0;  //!< line-search fraction of the LM step
  int worst_residual = -1;     //!< index of the largest scaled residual
  int evaluations = 0;
};

struct TrimSettings {
  int max_iterations = 100;
  double tolerance = 1e-12;       //!< stop when the scaled residual norm <= tolerance
  double step_tolerance = 1e-15;  //!< stop (stalled) when the scaled step is below this
  double fd_relative_step = kCbrtEpsilonTrim;  //!< central-difference Jacobian step (x scale)
  double lambda0 = 1e-6;          //!< initial damping
  //! Called after every accepted iteration (and once for the initial point); may be empty.
  std::function<void(const TrimIterate&)> trace;
  //! Set (e.g. by SIGINT) -> the solver stops before its next iteration, not converged, with the
  //! message "interrupted". May be null.
  const std::atomic<bool>* cancel = nullptr;
  static constexpr double kCbrtEpsilonTrim = 6.0554544523933395e-06;
};

struct TrimResult {
  bool converged = false;
  Vec z;                  //!< solution (or best point found)
  Vec residual;           //!< unscaled r(z)
  double residual_norm = 0.0;  //!< Euclidean norm of the scaled residual
  int iterations = 0;
  int evaluations = 0;
  std::vector<std::string> active_bounds;  //!< "name at lower bound 0.1" for each variable at a bound
  //! Indices of the unknowns at a bound that |r| pushes against (the gradient of |r|^2 points
  //! out of the box there): in a non-converged result, the bounds that prevent a solution.
  std::vector<int> binding;
  std::string message;                     //!< why it stopped
};

TrimResult solve_trim(const TrimProblem& p, const TrimSettings& s = {});
nlohmann::json to_json(const TrimResult& r, const TrimProblem& p);

}  // namespace fdyn
