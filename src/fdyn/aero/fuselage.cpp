#include "fdyn/aero/fuselage.hpp"

#include <algorithm>
#include <cmath>

#include "fdyn/math/simd.hpp"

namespace fdyn {

double munk_k2_minus_k1(double f) {
  if (f <= 1.0) return 0.0;  // sphere: no Munk moment
  const double e = std::sqrt(1.0 - 1.0 / (f * f));
  const double L = std::log((1.0 + e) / (1.0 - e));
  const double e3 = e * e * e;
  const double a0 = 2.0 * (1.0 - e * e) / e3 * (0.5 * L - e);
  const double b0 = 1.0 / (e * e) - (1.0 - e * e) / (2.0 * e3) * L;
  const double k1 = a0 / (2.0 - a0), k2 = b0 / (2.0 - b0);
  return k2 - k1;
}

void FuselageParams::finalize() {
  if (stations < 4 || stations > kMaxFuselageStations)
    throw InputError("fuselage: stations must be 4.." + std::to_string(kMaxFuselageStations));
  if (nose_length + tail_length > length) throw InputError("fuselage: nose_length + tail_length exceeds length");
  const double d_eq = std::sqrt(width * height);
  k21 = munk_k2_minus_k1(length / d_eq);
  frontal_area = 0.25 * kPi * width * height;
  auto scale = [&](double s) {  // s = distance from the nose
    if (s < nose_length) {
      const double t = 1.0 - s / nose_length;
      return std::sqrt(std::max(0.0, 1.0 - t * t));
    }
    if (s > length - tail_length) {
      const double t = (s - (length - tail_length)) / tail_length;
      return 1.0 - (1.0 - tail_width_ratio) * t;
    }
    return 1.0;
  };
  const double ds = length / stations;
  volume = 0.0;
  for (int i = 0; i < stations; ++i) {
    const double s = (i + 0.5) * ds;
    x[i] = nose_b.x() - s;  // the body runs aft (-X) from the nose
    dx[i] = ds;
    const double k = scale(s);
    w[i] = width * k;
    h[i] = height * k;
    A[i] = 0.25 * kPi * w[i] * h[i];
    // dA/ds, s measured aft from the nose (the direction the air passes the body).
    const double ka = scale(std::max(0.0, s - 0.5 * ds)), kb = scale(std::min(length, s + 0.5 * ds));
    dAds[i] = 0.25 * kPi * width * height * (kb * kb - ka * ka) / ds;
    volume += A[i] * ds;
  }
}

FuselageParams read_fuselage(const ConfigNode& n) {
  n.expect_keys({"length", "width", "height", "nose_length", "tail_length", "tail_width_ratio", "nose", "cx0", "cdc",
                 "eta_cf", "stations"});
  FuselageParams p;
  p.length = n["length"].positive(Dim::length);
  p.width = n["width"].positive(Dim::length);
  p.height = n["height"].positive(Dim::length);
  p.nose_length = n["nose_length"].positive(Dim::length);
  p.tail_length = n["tail_length"].positive(Dim::length);
  p.tail_width_ratio = n["tail_width_ratio"].in_range(0.0, 1.0);
  p.nose_b = n["nose"].vec3(Dim::length);
  p.cx0 = n["cx0"].in_range(0.0, 2.0);
  p.cdc = n["cdc"].in_range(0.0, 3.0);
  p.eta_cf = n["eta_cf"].in_range(0.0, 1.0);
  p.stations = n.get("stations") ? n["stations"].integer(4, kMaxFuselageStations) : 24;
  try {
    p.finalize();
  } catch (const InputError& e) {
    n.fail(e.what());
  }
  return p;
}

AeroLoads fuselage_loads(const FuselageParams& p, const AirframeKinematics& k) {
  AeroLoads out;
  const double rho = k.density;
  // d c / ds of the crossflow (c_y, c_z) from the rotation (s aft: x = x_nose - s):
  // v(x) = v0 + omega x (x e_x) gives dc_y/dx = omega_z, dc_z/dx = -omega_y.
  const double dcy = -k.omega_b.z(), dcz = k.omega_b.y();
  const double pot_per_u = -rho * p.k21;                    // potential term / u
  const double cf_per_c = -0.5 * rho * p.eta_cf * p.cdc;    // crossflow term / |c|
  // Two stations per vector (math/simd.hpp), the operations of the scalar form lane by lane; the
  // station loads are summed in station order afterwards (bit-identical to one station at a time).
  using simd::vd;
  const Vec3& va = k.v_air_b;
  const Vec3& om = k.omega_b;
  const double ay = p.nose_b.y() - k.cg_b.y(), az = p.nose_b.z() - k.cg_b.z();  // arm (pos - cg), y and z
  double t_fy[kMaxFuselageStations], t_fz[kMaxFuselageStations], t_mx[kMaxFuselageStations],
      t_my[kMaxFuselageStations], t_mz[kMaxFuselageStations];
  for (int i = 0; i < p.stations; i += simd::kLanes) {
    const vd ax = simd::load(p.x.data() + i) - k.cg_b.x();
    const vd u = simd::splat(va.x() + (om.y() * az - om.z() * ay));  // v_air + omega x (pos - cg)
    const vd cy = va.y() + (om.z() * ax - om.x() * az);
    const vd cz = va.z() + (om.x() * ay - om.y() * ax);
    const vd c = simd::sqrt(cy * cy + cz * cz);  // (hypot is slow; no overflow risk at airspeeds)
    const vd pot = pot_per_u * u;
    const vd cf = cf_per_c * c;
    const vd dAds = simd::load(p.dAds.data() + i), A = simd::load(p.A.data() + i), dx = simd::load(p.dx.data() + i);
    const vd fy = pot * (dAds * cy + A * dcy) + cf * simd::load(p.w.data() + i) * cy;
    const vd fz = pot * (dAds * cz + A * dcz) + cf * simd::load(p.h.data() + i) * cz;
    const vd Fy = fy * dx, Fz = fz * dx, Fx = simd::splat(0.0);
    simd::store(t_fy + i, Fy);
    simd::store(t_fz + i, Fz);
    simd::store(t_mx + i, ay * Fz - az * Fy);  // (pos - cg) x F
    simd::store(t_my + i, az * Fx - ax * Fz);
    simd::store(t_mz + i, ax * Fy - ay * Fx);
  }
  // Station order, two sums per vector: (F_y, F_z), (M_x, M_y), M_z (F_x gets only the +0 terms:
  // it stays +0, as summed one by one).
  vd f_yz = simd::splat(0.0), m_xy = simd::splat(0.0);
  double m_z = 0.0;
  for (int i = 0; i < p.stations; ++i) {
    f_yz = f_yz + vd{t_fy[i], t_fz[i]};
    m_xy = m_xy + vd{t_mx[i], t_my[i]};
    m_z += t_mz[i];
  }
  out.force_b = Vec3(0.0, f_yz[0], f_yz[1]);
  out.moment_b = Vec3(m_xy[0], m_xy[1], m_z);
  const Vec3 vc = k.point_velocity(p.nose_b);
  const Vec3 Fx(-0.5 * rho * p.cx0 * p.frontal_area * vc.norm() * vc.x(), 0.0, 0.0);
  out.force_b += Fx;
  out.moment_b += (p.nose_b - k.cg_b).cross(Fx);
  return out;
}

}  // namespace fdyn
