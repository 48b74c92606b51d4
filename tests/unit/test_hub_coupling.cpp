// The tiltrotor's rotor/body coupling (models/tiltrotor/hub_coupling.hpp) against the dense 6x6
// products of the full block matrices B, T (Eigen), on random rotations, hub positions and rotor
// responses made of rank-one terms: B y, B^T g, T l, the coupling T A B and the load change A B y,
// each to round-off (1e-14 of the entries' scale). Independent check of the algebra: B maps a pure
// angular acceleration to the hub's angular acceleration in shaft axes and the specific force
// omega-dot x r (rigid-body kinematics), and T maps a shaft-axis force at the hub to the same force
// and its moment r x F about the CG.
#include <gtest/gtest.h>

#include <random>

#include "fdyn/models/tiltrotor/hub_coupling.hpp"

namespace fdyn {
namespace {

Mat3 cross_matrix(const Vec3& r) {
  Mat3 X;
  X << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return X;
}

struct Dense {
  Mat6 B, T;
};
Dense dense(const Mat3& C_bs, const Mat3& R) {
  const Mat3 C_sb = C_bs.transpose();
  Dense d;
  d.B = Mat6::Zero();
  d.T = Mat6::Zero();
  d.B.block<3, 3>(0, 3) = C_sb;
  d.B.block<3, 3>(3, 0) = C_sb;
  d.B.block<3, 3>(3, 3) = -C_sb * R;
  d.T.block<3, 3>(0, 0) = C_bs;
  d.T.block<3, 3>(3, 0) = R * C_bs;
  d.T.block<3, 3>(3, 3) = C_bs;
  return d;
}

template <class A, class B>
void expect_close(const A& got, const B& want, double scale, const char* what, int trial) {
  for (Eigen::Index i = 0; i < want.size(); ++i)
    ASSERT_NEAR(got(i), want(i), 1e-14 * scale) << what << " element " << i << ", trial " << trial;
}

TEST(HubCoupling, FactoredMapsEqualTheDenseProducts) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Mat3 C_bs = Eigen::AngleAxisd(3.0 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    const Vec3 r(5.0 * u(rng), 2.0 * u(rng), 7.0 * u(rng));
    const Mat3 R = cross_matrix(r);
    RotorAccelerationResponse resp;
    resp.rank = 1 + static_cast<int>(rng() % kRotorMaxBlades);
    double scale_u = 0.0, scale_g = 0.0;
    for (int k = 0; k < resp.rank; ++k)
      for (int i = 0; i < 6; ++i) {
        resp.u(i, k) = std::ldexp(u(rng), static_cast<int>(rng() % 20) - 5);
        resp.g(i, k) = std::ldexp(u(rng), static_cast<int>(rng() % 20) - 5);
        scale_u = std::max(scale_u, std::abs(resp.u(i, k)));
        scale_g = std::max(scale_g, std::abs(resp.g(i, k)));
      }
    const HubCoupling h = hub_coupling(C_bs, r);
    const Dense d = dense(C_bs, R);
    const double s_r = 1.0 + r.norm();  // scale of B and T entries
    Vec6 y, l;
    for (int i = 0; i < 6; ++i) {
      y(i) = 10.0 * u(rng);
      l(i) = 10.0 * u(rng);
    }
    expect_close(hub_coupling_input(h, y), d.B * y, 10.0 * s_r, "B y", trial);
    expect_close(hub_coupling_output(h, l), d.T * l, 10.0 * s_r, "T l", trial);
    expect_close(hub_coupling_input_transpose(h, resp.g.col(0)), d.B.transpose() * resp.g.col(0), scale_g * s_r,
                 "B^T g", trial);
    const Mat6 A = resp.load();
    Mat6 K = Mat6::Zero();
    hub_coupling_add(h, resp, K);
    const double s_k = resp.rank * scale_u * scale_g * s_r * s_r;
    expect_close(K, d.T * A * d.B, s_k, "T A B", trial);
    const Vec6 da = hub_coupling_input(h, y);
    expect_close(hub_coupling_load_change(resp, da), A * d.B * y, 10.0 * s_k, "A B y", trial);
  }
}

TEST(HubCoupling, RigidBodyKinematicsOfTheMaps) {
  const Mat3 C_bs = Eigen::AngleAxisd(0.7, Vec3(0.3, 0.9, -0.2).normalized()).toRotationMatrix();
  const Vec3 r(1.5, 0.8, -4.0);
  const HubCoupling h = hub_coupling(C_bs, r);
  // y = [f; omega_dot]: the hub sees omega_dot (shaft axes) and f + omega_dot x r.
  const Vec3 f(0.4, -9.0, 1.2), wd(0.3, -0.5, 0.9);
  Vec6 y;
  y << f, wd;
  const Vec6 a = hub_coupling_input(h, y);
  const Vec3 wd_s = C_bs.transpose() * wd, f_s = C_bs.transpose() * (f + wd.cross(r));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a(i), wd_s(i), 1e-12);
    EXPECT_NEAR(a(3 + i), f_s(i), 1e-12);
  }
  // T applied to shaft-axis hub loads [F_s; M_s] gives the body loads [F_b; M_b + r x F_b].
  const Vec3 F_s(100.0, 2000.0, -50.0), M_s(30.0, -400.0, 12.0);
  const Vec3 F_b = C_bs * F_s, M_b = C_bs * M_s + r.cross(F_b);
  Vec6 l;
  l << F_s, M_s;
  const Vec6 t = hub_coupling_output(h, l);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(t(i), F_b(i), 1e-9);
    EXPECT_NEAR(t(3 + i), M_b(i), 1e-9);
  }
}

}  // namespace
}  // namespace fdyn
