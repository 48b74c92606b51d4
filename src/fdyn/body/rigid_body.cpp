#include "fdyn/body/rigid_body.hpp"

#include <Eigen/Eigenvalues>
#include <sstream>

namespace fdyn {

Mat3 inertia_tensor(double Ixx, double Iyy, double Izz, double Ixy, double Ixz, double Iyz) {
  Mat3 J;
  J << Ixx, -Ixy, -Ixz, -Ixy, Iyy, -Iyz, -Ixz, -Iyz, Izz;
  return J;
}

RigidBodyState RigidBodyState::from(const double* x) {
  RigidBodyState s;
  s.r_g = Vec3(x[0], x[1], x[2]);
  s.v_b = Vec3(x[3], x[4], x[5]);
  s.q_gb = Quat(x[6], x[7], x[8], x[9]);
  const double n = s.q_gb.norm();
  if (n > 0) s.q_gb.coeffs() /= n;
  s.omega_b = Vec3(x[10], x[11], x[12]);
  return s;
}

void RigidBodyState::to(double* x) const {
  for (int i = 0; i < 3; ++i) {
    x[rb::kPos + i] = r_g[i];
    x[rb::kVel + i] = v_b[i];
    x[rb::kOmega + i] = omega_b[i];
  }
  x[6] = q_gb.w();
  x[7] = q_gb.x();
  x[8] = q_gb.y();
  x[9] = q_gb.z();
}

void rigid_body_derivatives(const double* x, const MassProperties& mp, const Vec3& F_b, const Vec3& M_b,
                            double g, double* xdot) {
  const Vec3 w(x[10], x[11], x[12]);
  const Vec3 Iw = mp.inertia * w;
  const Vec3 wdot = mp.inertia.ldlt().solve(M_b - w.cross(Iw) - mp.inertia_rate * w);
  rigid_body_kinematics(x, F_b / mp.mass, wdot, g, xdot);
}

void rigid_body_kinematics(const double* x, const Vec3& specific_force_b, const Vec3& omega_dot_b, double g,
                           double* xdot) {
  const Vec3 v(x[3], x[4], x[5]);
  const Quat q_raw(x[6], x[7], x[8], x[9]);
  const double qn2 = q_raw.squaredNorm();
  const Quat q = Quat(q_raw.coeffs() / std::sqrt(qn2));
  const Vec3 w(x[10], x[11], x[12]);
  const Mat3 C_gb = q.toRotationMatrix();
  // Gravity in body axes from the DCM: g_b = C_bg (0, -g, 0)  (digest: -g(sin t, cos t cos g, -cos t sin g)).
  const Vec3 g_b = C_gb.transpose() * Vec3(0.0, -g, 0.0);
  const Vec3 vdot = specific_force_b + g_b - w.cross(v);
  const Vec3& wdot = omega_dot_b;
  const Vec3 rdot = C_gb * v;
  const Eigen::Vector4d qd = quat_derivative(q, w);
  // Norm-restoring term (Baumgarte): drives |q| back to 1 without changing the rotation.
  constexpr double kQuatRestoreGain = 1.0;  // [1/s]
  const double corr = kQuatRestoreGain * (1.0 - qn2);
  for (int i = 0; i < 3; ++i) {
    xdot[rb::kPos + i] = rdot[i];
    xdot[rb::kVel + i] = vdot[i];
    xdot[rb::kOmega + i] = wdot[i];
  }
  xdot[6] = qd[0] + corr * x[6];
  xdot[7] = qd[1] + corr * x[7];
  xdot[8] = qd[2] + corr * x[8];
  xdot[9] = qd[3] + corr * x[9];
}

const std::array<std::pair<const char*, const char*>, rb::kSize>& rigid_body_state_names() {
  static const std::array<std::pair<const char*, const char*>, rb::kSize> names = {{
      {"x_g", "m"}, {"y_g", "m"}, {"z_g", "m"}, {"V_x", "m/s"}, {"V_y", "m/s"}, {"V_z", "m/s"},
      {"q_w", "1"}, {"q_x", "1"}, {"q_y", "1"}, {"q_z", "1"},
      {"omega_x", "rad/s"}, {"omega_y", "rad/s"}, {"omega_z", "rad/s"}}};
  return names;
}

std::string inertia_tensor_problem(const Mat3& J) {
  if (!J.allFinite()) return "a finite inertia tensor";
  const Eigen::SelfAdjointEigenSolver<Mat3> es(0.5 * (J + J.transpose()));
  const Vec3 ev = es.eigenvalues();  // ascending
  std::ostringstream os;
  if (ev.minCoeff() <= 0.0) {
    os << "a positive-definite inertia tensor (its principal moments are " << ev.transpose() << " kg m^2)";
    return os.str();
  }
  if (ev[2] > ev[0] + ev[1] * (1 + 1e-9)) {
    os << "principal moments that satisfy the triangle inequality (largest <= sum of the other two; they are "
       << ev.transpose() << " kg m^2)";
    return os.str();
  }
  return "";
}

}  // namespace fdyn
