// The tiltrotor's rotor/body coupling matrices from their 3x3 blocks (models/tiltrotor/
// hub_coupling.hpp) against the dense 6x6 products of the full block matrices B, T (Eigen), on
// random rotations, hub positions and acceleration responses: equal bit for bit (== per element,
// which treats the two signs of zero as equal, the only difference the block form allows).
// Independent check of the algebra: B maps a pure angular acceleration to the hub's angular
// acceleration in shaft axes and the specific force omega-dot x r (rigid-body kinematics), and
// T maps a shaft-axis force at the hub to the same force and its moment r x F about the CG.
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

TEST(HubCoupling, BlockFormEqualsDenseProductsBitForBit) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Mat3 C_bs = Eigen::AngleAxisd(3.0 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    const Vec3 r(5.0 * u(rng), 2.0 * u(rng), 7.0 * u(rng));
    const Mat3 R = cross_matrix(r);
    Mat6 A;
    for (int i = 0; i < 36; ++i) A(i) = std::ldexp(u(rng), static_cast<int>(rng() % 30) - 10);
    if (trial % 7 == 0) A.row(static_cast<int>(rng() % 6)).setZero();  // exact zeros as the rotor gives them
    HubCoupling h;
    hub_coupling(C_bs, R, A, h);
    const Dense d = dense(C_bs, R);
    const Mat6 AB = A * d.B;
    const Mat6 TAB = d.T * AB;
    Vec6 y;
    for (int i = 0; i < 6; ++i) y(i) = 10.0 * u(rng);
    const Vec6 By = d.B * y;
    const Vec6 hy = hub_coupling_input(h, y);
    for (int i = 0; i < 36; ++i) {
      ASSERT_EQ(h.AB(i), AB(i)) << "AB element " << i << ", trial " << trial;
      ASSERT_EQ(h.TAB(i), TAB(i)) << "TAB element " << i << ", trial " << trial;
    }
    for (int i = 0; i < 6; ++i) ASSERT_EQ(hy(i), By(i)) << "B y element " << i << ", trial " << trial;
  }
}

TEST(HubCoupling, RigidBodyKinematicsOfTheBlocks) {
  const Mat3 C_bs = Eigen::AngleAxisd(0.7, Vec3(0.3, 0.9, -0.2).normalized()).toRotationMatrix();
  const Vec3 r(1.5, 0.8, -4.0);
  HubCoupling h;
  hub_coupling(C_bs, cross_matrix(r), Mat6::Identity(), h);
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
  // T's blocks applied to shaft-axis hub loads [F_s; M_s] give the body loads [F_b; M_b + r x F_b].
  const Vec3 F_s(100.0, 2000.0, -50.0), M_s(30.0, -400.0, 12.0);
  const Vec3 F_b = C_bs * F_s, M_b = C_bs * M_s + r.cross(F_b);
  const Vec3 F_t = h.C_bs * F_s, M_t = h.RC * F_s + h.C_bs * M_s;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(F_t(i), F_b(i), 1e-9);
    EXPECT_NEAR(M_t(i), M_b(i), 1e-9);
  }
}

}  // namespace
}  // namespace fdyn
