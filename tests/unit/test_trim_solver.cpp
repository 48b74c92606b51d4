// Levenberg-Marquardt trim solver on known nonlinear systems.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "fdyn/analysis/trim_solver.hpp"

namespace fdyn {
namespace {

// Circle x^2 + y^2 = 4 and hyperbola x y = 1: exact root x = sqrt(2 + sqrt 3), y = 1/x.
TEST(TrimSolver, SolvesCircleHyperbola) {
  TrimProblem p;
  p.unknowns = {{"x", 3.0, 0.0, 10.0, 1.0}, {"y", 0.1, 0.0, 10.0, 1.0}};
  p.residual_names = {"circle", "hyperbola"};
  p.residual = [](const Vec& z, Vec& r) {
    r.resize(2);
    r << z[0] * z[0] + z[1] * z[1] - 4.0, z[0] * z[1] - 1.0;
  };
  const TrimResult t = solve_trim(p);
  ASSERT_TRUE(t.converged) << t.message;
  const double x = std::sqrt(2.0 + std::sqrt(3.0));
  EXPECT_NEAR(t.z[0], x, 1e-12);
  EXPECT_NEAR(t.z[1], 1.0 / x, 1e-12);
  EXPECT_LE(t.residual_norm, 1e-12);
  EXPECT_GT(t.iterations, 0);
  EXPECT_TRUE(t.active_bounds.empty());
}

// A cancel flag set during the solve (here by the residual itself after a few evaluations, as a
// signal handler would) stops the solver at its next iteration: not converged, "interrupted".
TEST(TrimSolver, StopsWhenCancelled) {
  std::atomic<bool> cancel{false};
  int evaluations = 0;
  TrimProblem p;
  p.unknowns = {{"x", -1.2, -5, 5, 1}, {"y", 1.0, -5, 5, 1}};
  p.residual_names = {"r1", "r2"};
  p.residual = [&](const Vec& z, Vec& r) {
    if (++evaluations == 6) cancel = true;  // during the first iteration
    r.resize(2);
    r << 10.0 * (z[1] - z[0] * z[0]), 1.0 - z[0];
  };
  TrimSettings s;
  s.cancel = &cancel;
  const TrimResult t = solve_trim(p, s);
  EXPECT_FALSE(t.converged);
  EXPECT_EQ(t.message.rfind("interrupted", 0), 0u) << t.message;
  EXPECT_EQ(t.iterations, 1);  // the iteration under way ends, no further one starts
  // Without the flag the same problem converges (SolvesRosenbrockFromFarAway).
}

// Rosenbrock's valley as a residual system r = (10 (y - x^2), 1 - x): root (1, 1) from far away.
TEST(TrimSolver, SolvesRosenbrockFromFarAway) {
  TrimProblem p;
  p.unknowns = {{"x", -1.2, -5, 5, 1}, {"y", 1.0, -5, 5, 1}};
  p.residual_names = {"r1", "r2"};
  p.residual = [](const Vec& z, Vec& r) {
    r.resize(2);
    r << 10.0 * (z[1] - z[0] * z[0]), 1.0 - z[0];
  };
  const TrimResult t = solve_trim(p);
  ASSERT_TRUE(t.converged) << t.message;
  EXPECT_NEAR(t.z[0], 1.0, 1e-10);
  EXPECT_NEAR(t.z[1], 1.0, 1e-10);
}

// x^2 = 4 with x restricted to [-1, 1]: no root; the solver stops at the bound and says so.
TEST(TrimSolver, ReportsBindingBound) {
  TrimProblem p;
  p.unknowns = {{"x", 0.5, -1.0, 1.0, 1.0}};
  p.residual_names = {"r"};
  p.residual = [](const Vec& z, Vec& r) {
    r.resize(1);
    r << z[0] * z[0] - 4.0;
  };
  const TrimResult t = solve_trim(p);
  EXPECT_FALSE(t.converged);
  ASSERT_EQ(t.active_bounds.size(), 1u);
  EXPECT_NE(t.active_bounds[0].find("upper"), std::string::npos);
  EXPECT_NE(t.message.find("binding"), std::string::npos) << t.message;
  EXPECT_NEAR(t.z[0], 1.0, 1e-12);
}

TEST(TrimSolver, NonFiniteResidualIsReported) {
  TrimProblem p;
  p.unknowns = {{"x", -1.0}};
  p.residual_names = {"r"};
  p.residual = [](const Vec& z, Vec& r) {
    r.resize(1);
    r << std::sqrt(z[0]);
  };
  const TrimResult t = solve_trim(p);
  EXPECT_FALSE(t.converged);
  EXPECT_NE(t.message.find("not finite"), std::string::npos);
}

}  // namespace
}  // namespace fdyn
