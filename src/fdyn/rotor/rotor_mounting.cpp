//! Where a rotor sits on the airframe (declared in rotor.hpp): mounting read from a file, the
//! shaft pose at a tilt angle, hub kinematics from the body motion, and hub loads back to body axes.
#include <cmath>

#include "fdyn/math/rotation.hpp"
#include "fdyn/rotor/rotor.hpp"

namespace fdyn {

RotorMounting load_rotor_mounting(const ConfigNode& n) {
  n.expect_keys({"position", "shaft_orientation", "hub_offset", "tilt_axis", "tilt_ref"});
  RotorMounting m;
  m.pivot_b = n["position"].vec3(Dim::length);
  if (auto h = n.get("hub_offset")) m.hub_from_pivot_s = h->vec3(Dim::length);
  if (auto so = n.get("shaft_orientation")) {
    so->expect_keys({"yaw", "pitch", "roll"});
    EulerAngles e;
    e.psi = so->number_or("yaw", 0.0, Dim::angle);
    e.theta = so->number_or("pitch", 0.0, Dim::angle);
    e.gamma = so->number_or("roll", 0.0, Dim::angle);
    // Same sequence as body relative to normal axes: C_s_b = dcm(e), so shaft -> body = transpose.
    m.C_b_s0 = dcm_body_from_normal(e).transpose();
  }
  if (auto t = n.get("tilt_axis")) {
    const Vec3 a = t->vec3();
    if (a.norm() < 1e-9) t->fail("a non-zero axis");
    m.tilt_axis_b = a.normalized();
  }
  if (auto t = n.get("tilt_ref")) m.tilt_ref = t->in_range(-kPi, kPi, Dim::angle);
  return m;
}

MountingPose mounting_pose(const RotorMounting& m, double tilt) {
  return mounting_pose(m, std::cos(tilt), std::sin(tilt), std::cos(m.tilt_ref), std::sin(m.tilt_ref));
}

MountingPose mounting_pose(const RotorMounting& m, double cos_tilt, double sin_tilt, double cos_ref, double sin_ref) {
  // Rotation by t = tilt - tilt_ref about the unit axis k (Rodrigues): R = c I + s [k]x + (1 - c) k k^T,
  // with c, s of the difference from those of the two angles.
  const double c = cos_tilt * cos_ref + sin_tilt * sin_ref, s = sin_tilt * cos_ref - cos_tilt * sin_ref;
  const Vec3& k = m.tilt_axis_b;
  const Vec3 sk = s * k, ck = (1.0 - c) * k;
  Mat3 Rt;
  Rt(0, 0) = ck.x() * k.x() + c;
  Rt(1, 1) = ck.y() * k.y() + c;
  Rt(2, 2) = ck.z() * k.z() + c;
  Rt(0, 1) = ck.x() * k.y() - sk.z();
  Rt(1, 0) = ck.x() * k.y() + sk.z();
  Rt(0, 2) = ck.x() * k.z() + sk.y();
  Rt(2, 0) = ck.x() * k.z() - sk.y();
  Rt(1, 2) = ck.y() * k.z() - sk.x();
  Rt(2, 1) = ck.y() * k.z() + sk.x();
  MountingPose p;
  p.C_bs = Rt * m.C_b_s0;
  p.hub_b = m.pivot_b + p.C_bs * m.hub_from_pivot_s;
  return p;
}

void hub_kinematics(const RotorMounting& m, const MountingPose& pose, const Vec3& v_air_b, const Vec3& omega_b,
                    const Vec3& omega_dot_b, const Vec3& specific_force_b, double tilt_rate, double tilt_accel,
                    RotorInput& in) {
  const Mat3 C_sb = pose.C_bs.transpose();
  const Vec3 r = pose.hub_b;
  // Hub velocity relative to the pivot due to tilting: (tilt_rate axis) x (hub - pivot).
  const Vec3 arm = r - m.pivot_b;
  const Vec3 wt = tilt_rate * m.tilt_axis_b;
  const Vec3 v_hub_b = v_air_b + omega_b.cross(r) + wt.cross(arm);
  const Vec3 w_shaft_b = omega_b + wt;
  const Vec3 wd_shaft_b = omega_dot_b + tilt_accel * m.tilt_axis_b + omega_b.cross(wt);
  // Specific force at the hub: rigid-body transport to r plus the motion of the hub on its tilting
  // arm relative to the body (relative acceleration and Coriolis term).
  const Vec3 v_rel = wt.cross(arm);
  const Vec3 a_rel = (tilt_accel * m.tilt_axis_b).cross(arm) + wt.cross(v_rel);
  const Vec3 f_hub_b = specific_force_b + omega_dot_b.cross(r) + omega_b.cross(omega_b.cross(r)) +
                       2.0 * omega_b.cross(v_rel) + a_rel;
  in.v_air_s = C_sb * v_hub_b;
  in.omega_s = C_sb * w_shaft_b;
  in.omega_dot_s = C_sb * wd_shaft_b;
  in.specific_force_s = C_sb * f_hub_b;
}

void loads_to_body(const MountingPose& pose, const RotorLoads& loads, Vec3& force_b, Vec3& moment_b) {
  force_b = pose.C_bs * loads.force_s;
  moment_b = pose.C_bs * loads.moment_s + pose.hub_b.cross(force_b);
}

}  // namespace fdyn
