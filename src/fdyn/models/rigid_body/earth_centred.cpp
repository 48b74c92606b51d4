#include "fdyn/models/rigid_body/earth_centred.hpp"

#include <cmath>

#include "fdyn/io/errors.hpp"

namespace fdyn {

namespace {
constexpr int kR = 0, kV = 3, kQ = 6, kW = 10;
Quat quat_at(const Vec& x) { return Quat(x[kQ], x[kQ + 1], x[kQ + 2], x[kQ + 3]).normalized(); }
}  // namespace

EarthCentredVehicle::EarthCentredVehicle(VehiclePtr inner, const Earth& earth, const GeoOrigin& origin,
                                         bool rates_wrt_earth)
    : inner_(std::move(inner)), earth_(earth), origin_(origin), rates_wrt_earth_(rates_wrt_earth) {
  body_ = dynamic_cast<const RigidBodyVehicle*>(inner_.get());
  if (!body_)
    throw InputError("vehicle '" + inner_->name() + "' (type " + inner_->type() +
                     ") cannot fly over a round Earth: only rigid-body vehicles can (environment: earth: flat)");
  states_ = {{"x_ecef", "m"},  {"y_ecef", "m"},  {"z_ecef", "m"},    {"V_x_ecef", "m/s"}, {"V_y_ecef", "m/s"},
             {"V_z_ecef", "m/s"}, {"q_w", "1"},  {"q_x", "1"},       {"q_y", "1"},        {"q_z", "1"},
             {"omega_x", "rad/s"}, {"omega_y", "rad/s"}, {"omega_z", "rad/s"}};
  outputs_ = standard_output_signals();
  outputs_.insert(outputs_.end(),
                  {{"latitude", "deg", "geodetic latitude"},
                   {"longitude", "deg", "longitude"},
                   {"altitude_msl", "m", "height above the ellipsoid (sphere)"},
                   {"V_north", "m/s", "Earth-relative velocity, north"},
                   {"V_east", "m/s", "Earth-relative velocity, east"},
                   {"V_down", "m/s", "Earth-relative velocity, down"},
                   {"p_inertial", "deg/s", "body roll rate w.r.t. inertial space (NED body axes)"},
                   {"q_inertial", "deg/s", "body pitch rate w.r.t. inertial space (NED body axes)"},
                   {"r_inertial", "deg/s", "body yaw rate w.r.t. inertial space (NED body axes)"},
                   {"heading", "deg", "NED yaw angle relative to the local north, east positive (= -psi)"},
                   {"gravity", "m/s^2", "gravitational acceleration magnitude (no centrifugal term)"},
                   {"rho", "kg/m^3", "air density"},
                   {"mach", "1", "Mach number"},
                   {"q_bar", "Pa", "dynamic pressure"},
                   {"x_ecef", "m", "position, ECEF"},
                   {"y_ecef", "m", "position, ECEF"},
                   {"z_ecef", "m", "position, ECEF"}});
  const auto& io = inner_->outputs();
  for (size_t i = kStandardOutputCount; i < io.size(); ++i) {
    bool dup = false;
    for (const auto& s : outputs_) dup = dup || s.name == io[i].name;
    Signal s = io[i];
    if (dup) s.name = "local_" + s.name;
    outputs_.push_back(s);
    ++inner_extra_;
  }
}

EarthCentredVehicle::Local EarthCentredVehicle::local(const Vec& x) const {
  const Earth& earth = earth_;
  Local L;
  const Vec3 r(x[kR], x[kR + 1], x[kR + 2]);
  L.geo = earth.geodetic_from_ecef(r);
  L.C_le = C_local_from_ecef(L.geo.latitude, L.geo.longitude);
  const Quat q_eb = quat_at(x);
  L.C_eb = q_eb.toRotationMatrix();
  RigidBodyState s;
  s.r_g = Vec3(0.0, L.geo.altitude, 0.0);
  s.v_b = L.C_eb.transpose() * Vec3(x[kV], x[kV + 1], x[kV + 2]);
  s.q_gb = Quat(L.C_le * L.C_eb);
  s.omega_b = Vec3(x[kW], x[kW + 1], x[kW + 2]);
  L.x13.resize(rb::kSize);
  s.to(L.x13.data());
  return L;
}

Vec EarthCentredVehicle::initial_state(const InitialCondition& ic, const Environment& env) const {
  const Earth& E = earth_;
  const Geodetic g0{deg2rad(origin_.latitude_deg), deg2rad(origin_.longitude_deg), origin_.altitude_m};
  const Mat3 C_le0 = C_local_from_ecef(g0.latitude, g0.longitude);
  Geodetic gh = g0;
  gh.altitude += ic.position_g.y();
  const Vec3 r0 = E.ecef_from_geodetic(gh) + C_le0.transpose() * Vec3(ic.position_g.x(), 0.0, ic.position_g.z());
  // The flat-Earth state at the start point (local normal axes there) gives v_b, attitude and rates.
  const Geodetic g = E.geodetic_from_ecef(r0);
  const Mat3 C_le = C_local_from_ecef(g.latitude, g.longitude);
  InitialCondition lic = ic;
  lic.position_g = Vec3(0.0, g.altitude, 0.0);
  Vec x13 = inner_->initial_state(lic, env);
  const RigidBodyState s = RigidBodyState::from(x13.data());
  const Mat3 C_eb = C_le.transpose() * s.q_gb.toRotationMatrix();
  const Quat q_eb(C_eb);
  Vec3 w = s.omega_b;
  if (rates_wrt_earth_) w += C_eb.transpose() * E.omega_e();
  const Vec3 v_e = C_eb * s.v_b;
  Vec x(rb::kSize);
  for (int i = 0; i < 3; ++i) x[kR + i] = r0[i], x[kV + i] = v_e[i], x[kW + i] = w[i];
  x[kQ] = q_eb.w(), x[kQ + 1] = q_eb.x(), x[kQ + 2] = q_eb.y(), x[kQ + 3] = q_eb.z();
  return x;
}

void EarthCentredVehicle::derivatives(double t, const Vec& x, const Vec& u, const Environment& env, Vec& xdot) const {
  const Earth& E = earth_;
  const Local L = local(x);
  Vec3 F_b, M_b;
  body_->aero_loads(t, L.x13, u, env, F_b, M_b);
  const MassProperties& mp = body_->params().mass;
  const Vec3 r(x[kR], x[kR + 1], x[kR + 2]), v(x[kV], x[kV + 1], x[kV + 2]), w(x[kW], x[kW + 1], x[kW + 2]);
  const Vec3 we = E.omega_e();
  const Vec3 vdot = L.C_eb * F_b / mp.mass + E.gravitation(r) - 2.0 * we.cross(v) - we.cross(we.cross(r));
  const Vec3 wdot = mp.inertia.ldlt().solve(M_b - w.cross(mp.inertia * w) - mp.inertia_rate * w);
  const Vec3 w_rel = w - L.C_eb.transpose() * we;
  const Quat q_raw(x[kQ], x[kQ + 1], x[kQ + 2], x[kQ + 3]);
  const double qn2 = q_raw.squaredNorm();
  const Eigen::Vector4d qd = quat_derivative(Quat(q_raw.coeffs() / std::sqrt(qn2)), w_rel);
  const double corr = 1.0 - qn2;  // norm-restoring term, gain 1/s (as body/rigid_body.cpp)
  for (int i = 0; i < 3; ++i) xdot[kR + i] = v[i], xdot[kV + i] = vdot[i], xdot[kW + i] = wdot[i];
  for (int i = 0; i < 4; ++i) xdot[kQ + i] = qd[i] + corr * x[kQ + i];
}

void EarthCentredVehicle::output(double t, const Vec& x, const Vec& u, const Environment& env, Vec& y) const {
  const Earth& E = earth_;
  const Local L = local(x);
  Vec yi(inner_->outputs().size());
  inner_->output(t, L.x13, u, env, yi);
  for (int i = 0; i < kStandardOutputCount; ++i) y[i] = yi[i];
  // Position: north/east of the origin on its tangent plane, height = geodetic altitude.
  const Geodetic g0{deg2rad(origin_.latitude_deg), deg2rad(origin_.longitude_deg), origin_.altitude_m};
  const Vec3 r(x[kR], x[kR + 1], x[kR + 2]);
  const Vec3 d = C_local_from_ecef(g0.latitude, g0.longitude) * (r - E.ecef_from_geodetic(g0));
  y[0] = d.x();
  y[1] = L.geo.altitude;
  y[2] = d.z();
  y[15] = L.geo.altitude;
  const Vec3 v_l = L.C_le * Vec3(x[kV], x[kV + 1], x[kV + 2]);
  const AtmosphereState atm = env.atmosphere.at(L.geo.altitude);
  const double V = yi[6];
  int k = kStandardOutputCount;
  y[k++] = rad2deg(L.geo.latitude);
  y[k++] = rad2deg(L.geo.longitude);
  y[k++] = L.geo.altitude;
  y[k++] = v_l.x();
  y[k++] = v_l.z();
  y[k++] = -v_l.y();
  // GOST body (X fwd, Y up, Z right) to NED body (X fwd, Y right, Z down): p = w_x, q = w_z, r = -w_y.
  y[k++] = rad2deg(x[kW]);
  y[k++] = rad2deg(x[kW + 2]);
  y[k++] = -rad2deg(x[kW + 1]);
  y[k++] = -yi[10];
  y[k++] = E.gravitation(r).norm();
  y[k++] = atm.density;
  y[k++] = V / atm.speed_of_sound;
  y[k++] = 0.5 * atm.density * V * V;
  y[k++] = r.x();
  y[k++] = r.y();
  y[k++] = r.z();
  for (int i = 0; i < inner_extra_; ++i) y[k++] = yi[kStandardOutputCount + i];
}

void EarthCentredVehicle::normalize(Vec& x) const {
  Eigen::Map<Eigen::Vector4d> q(x.data() + kQ);
  q.normalize();
}

std::optional<std::string> EarthCentredVehicle::check_state(double t, const Vec& x) const {
  const Vec3 r(x[kR], x[kR + 1], x[kR + 2]);
  if (r.norm() < 1.0e6) return std::string("position within 1000 km of the Earth's centre");
  Vec x13(rb::kSize);
  x13.setZero();
  for (int i = 0; i < 3; ++i) x13[rb::kVel + i] = x[kV + i], x13[rb::kOmega + i] = x[kW + i];
  x13[rb::kQuat] = 1.0;
  return inner_->check_state(t, x13);
}

VehiclePtr make_earth_centred(VehiclePtr v, const Earth& earth, const GeoOrigin& origin, bool rates_wrt_earth) {
  if (!earth.round()) return v;
  return std::make_shared<EarthCentredVehicle>(std::move(v), earth, origin, rates_wrt_earth);
}

}  // namespace fdyn
