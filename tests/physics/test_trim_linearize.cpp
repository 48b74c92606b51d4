//! Linearization: the generic rigid body against its analytic Jacobian; the tiltrotor's
//! eigenvalues against a halved difference step; the linearize / trim-map commands end to end.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "../support/test_util.hpp"
#include "fdyn/analysis/linearize.hpp"
#include "fdyn/body/rigid_body.hpp"
#include "fdyn/models/tiltrotor/tiltrotor_linear.hpp"
#include "../support/tiltrotor_fixture.hpp"

namespace fdyn {
namespace {

Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

//! A force-free rigid body (gravity only) as a Vehicle: eqs. of paper 000 (2) with F = M = 0.
class FreeBody final : public Vehicle {
 public:
  FreeBody() {
    for (const auto& [n, u] : rigid_body_state_names()) st_.push_back({n, u});
    mp_.mass = 1200.0;
    mp_.inertia = inertia_tensor(1000.0, 3000.0, 2500.0, -150.0);
  }
  std::string type() const override { return "free_body"; }
  std::string name() const override { return "free"; }
  const std::vector<Signal>& states() const override { return st_; }
  const std::vector<Signal>& inputs() const override { return in_; }
  const std::vector<Signal>& outputs() const override { return out_; }
  Vec initial_state(const InitialCondition&, const Environment&) const override { return Vec::Zero(rb::kSize); }
  Vec default_input() const override { return Vec(0); }
  void derivatives(double, const Vec& x, const Vec&, const Environment& env, Vec& xd) const override {
    xd.resize(rb::kSize);
    rigid_body_derivatives(x.data(), mp_, Vec3::Zero(), Vec3::Zero(), env.gravity.at(0.0), xd.data());
  }
  void output(double, const Vec&, const Vec&, const Environment&, Vec& y) const override { y.resize(0); }
  MassProperties mp_;

 private:
  std::vector<Signal> st_, in_, out_;
};

// Analytic Jacobian blocks of the rigid-body equations (any 6-DOF text, e.g. Stevens & Lewis
// ch. 1): r_dot = C_gb v (d/dv = C_gb), v_dot = F/m + g_b - omega x v (d/dv = -[omega x],
// d/domega = [v x]), omega_dot = J^-1 (M - omega x J omega) (d/domega = J^-1 ([J omega x] - [omega x] J)).
// Tolerance 1e-7 relative (central differences with the cbrt(eps) rule: O(h^2) ~ 4e-11).
TEST(LinearizeRigidBody, MatchesAnalyticJacobian) {
  const FreeBody b;
  Environment env;
  Vec x = Vec::Zero(rb::kSize);
  RigidBodyState s;
  s.r_g = Vec3(10, 500, -3);
  s.v_b = Vec3(60, -3, 2);
  EulerAngles e;
  e.theta = 0.1;
  e.psi = 0.3;
  e.gamma = -0.2;
  s.q_gb = quat_normal_from_body(e);
  s.omega_b = Vec3(0.2, -0.1, 0.15);
  s.to(x.data());
  const LinearModel lm = linearize(b, env, 0.0, x, Vec(0));
  const Mat3 Cgb = s.q_gb.toRotationMatrix();
  const Mat3 J = b.mp_.inertia, Ji = J.inverse();
  const Mat3 dv_dv = -skew(s.omega_b), dv_dw = skew(s.v_b);
  const Mat3 dw_dw = Ji * (skew(J * s.omega_b) - skew(s.omega_b) * J);
  auto blk = [&](int r, int c) { return Mat3(lm.A.block<3, 3>(r, c)); };
  EXPECT_LT((blk(rb::kPos, rb::kVel) - Cgb).norm(), 1e-7);
  EXPECT_LT((blk(rb::kVel, rb::kVel) - dv_dv).norm(), 1e-7);
  EXPECT_LT((blk(rb::kVel, rb::kOmega) - dv_dw).norm(), 1e-7 * dv_dw.norm());
  EXPECT_LT((blk(rb::kOmega, rb::kOmega) - dw_dw).norm(), 1e-7 * std::max(1.0, dw_dw.norm()));
  EXPECT_LT(blk(rb::kOmega, rb::kVel).norm(), 1e-9);  // no aerodynamics: no velocity coupling
}

const TiltrotorVehicle& averaged() { return test::tiltrotor_averaged(); }

// The tiltrotor's eigenvalues change by no more than 1 % when the difference step
// halves (airplane cruise, full model incl. rotor states, and the residualized rigid model).
TEST(LinearizeTiltrotor, EigenvaluesInsensitiveToHalvingTheStep) {
  const auto& v = averaged();
  Environment env;
  TiltrotorTrimSpec s;
  s.delta = 0.0;
  s.airspeed = 80.0;
  const auto r = trim_tiltrotor(v, env, s);
  ASSERT_TRUE(r.within_limits) << r.message;
  for (bool rigid : {false, true}) {
    TiltrotorLinearOptions o;
    o.rigid = rigid;
    const auto l1 = linearize_tiltrotor(v, env, r.x, r.u, o);
    o.relative_step *= 0.5;
    const auto l2 = linearize_tiltrotor(v, env, r.x, r.u, o);
    const Eigen::VectorXcd e1 = sorted_eigenvalues(l1.A), e2 = sorted_eigenvalues(l2.A);
    ASSERT_EQ(e1.size(), e2.size());
    const double big = e1.cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i < e1.size(); ++i) {
      double best = 1e300;  // nearest eigenvalue of the other set
      for (Eigen::Index j = 0; j < e2.size(); ++j) best = std::min(best, std::abs(e1(i) - e2(j)));
      // 1 % of |lambda|, with a floor of 1e-6 of the spectral radius for the neutral roots
      EXPECT_LE(best, std::max(0.01 * std::abs(e1(i)), 1e-6 * big)) << "rigid " << rigid << " lambda " << e1(i);
    }
  }
}

TEST(LinearizeCli, WritesJsonAndMatlabAndTrimMapWritesCsv) {
  test::TempDir d;
  const std::string tr = test::source_path("data/vehicles/tiltrotor_paper000.yaml").string();
  auto r = test::run_fdyn("linearize " + tr + " -V 80 -d 0 --rigid --outputs alpha,V -q --json " +
                          (d.path() / "l.json").string() + " --matlab " + (d.path() / "l.m").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream jf(d.path() / "l.json");
  const auto j = nlohmann::json::parse(jf);
  EXPECT_EQ(j["A"].size(), 11u);
  EXPECT_EQ(j["C"].size(), 2u);
  EXPECT_FALSE(j["modes"].empty());
  EXPECT_TRUE(std::filesystem::exists(d.path() / "l.m"));
  r = test::run_fdyn("trim-map " + tr + " --speeds 0 80 40 --nacelles 0 90 90 -q --out " + (d.path() / "map").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream cf(d.path() / "map/trim_map.csv");
  std::string line;
  int rows = 0;
  while (std::getline(cf, line)) ++rows;
  EXPECT_EQ(rows, 1 + 3 * 2);
  EXPECT_TRUE(std::filesystem::exists(d.path() / "map/power_curve.csv"));
  EXPECT_TRUE(std::filesystem::exists(d.path() / "map/trim_map.json"));
}

}  // namespace
}  // namespace fdyn
