#include "fdyn/aero/daveml_aero.hpp"

#include <cmath>

#include "fdyn/io/errors.hpp"

namespace fdyn {

namespace {
constexpr double kFt = 0.3048;
// Factor from SI to a DAVE-ML unit string (AIAA S-119 unit names), or NaN if unknown.
double si_to(const std::string& u) {
  if (u == "ft_s" || u == "ft") return 1.0 / kFt;
  if (u == "m_s" || u == "m" || u == "rad" || u == "rad_s" || u == "nd" || u.empty() || u == "m2") return 1.0;
  if (u == "kt") return 3600.0 / 1852.0;
  if (u == "deg" || u == "deg_s") return 180.0 / 3.14159265358979323846;
  if (u == "ft2") return 1.0 / (kFt * kFt);
  return std::nan("");
}
}  // namespace

DavemlAero::DavemlAero(const std::filesystem::path& file, const std::map<std::string, double>& overrides)
    : m_(DavemlModel::load(file)) {
  auto input = [&](const char* name) {
    In in;
    in.var = m_.find(name);
    if (in.var >= 0) {
      const std::string u = m_.variables()[static_cast<std::size_t>(in.var)].units;
      in.scale = si_to(u);
      if (std::isnan(in.scale))
        throw InputError(file.string() + ": variable '" + name + "': unit '" + u + "' not understood");
    }
    return in;
  };
  V_ = input("trueAirspeed");
  alpha_ = input("angleOfAttack");
  beta_ = input("angleOfSideslip");
  p_ = input("bodyAngularRate_Roll");
  q_ = input("bodyAngularRate_Pitch");
  r_ = input("bodyAngularRate_Yaw");
  de_ = input("elevatorDeflection");
  da_ = input("aileronDeflection");
  dr_ = input("rudderDeflection");
  cx_ = m_.find("aeroBodyForceCoefficient_X");
  cy_ = m_.find("aeroBodyForceCoefficient_Y");
  cz_ = m_.find("aeroBodyForceCoefficient_Z");
  cd_ = m_.find("totalCoefficientOfDrag");
  cl_ = m_.find("totalCoefficientOfLift");
  croll_ = m_.find("aeroBodyMomentCoefficient_Roll");
  cpitch_ = m_.find("aeroBodyMomentCoefficient_Pitch");
  cyaw_ = m_.find("aeroBodyMomentCoefficient_Yaw");
  if (cx_ < 0 && cz_ < 0 && cd_ < 0 && cl_ < 0 && croll_ < 0 && cpitch_ < 0 && cyaw_ < 0)
    throw InputError(file.string() + ": no standard aerodynamic coefficient outputs (aeroBodyForceCoefficient_X, "
                                     "totalCoefficientOfDrag, aeroBodyMomentCoefficient_Roll, ...)");
  for (const auto& [k, v] : overrides) {
    const int i = m_.find(k);
    if (i < 0) throw InputError(file.string() + ": no variable '" + k + "' to set");
    held_.emplace_back(i, v);
  }
  const auto v0 = m_.evaluate(held_);
  auto ref = [&](const char* name, double& out) {
    const int i = m_.find(name);
    if (i < 0) return;
    const double f = si_to(m_.variables()[static_cast<std::size_t>(i)].units);
    if (std::isnan(f) || !(v0[static_cast<std::size_t>(i)] > 0.0))
      throw InputError(file.string() + ": variable '" + std::string(name) + "': expected a positive length/area in ft, m, ft2 or m2");
    out = v0[static_cast<std::size_t>(i)] / f;
  };
  ref("referenceWingArea", area_);
  ref("referenceWingSpan", span_);
  ref("referenceWingChord", chord_);
}

void DavemlAero::coefficients(const Vec3& v_air_b, const Vec3& omega_b, double delta_e, double delta_a,
                              double delta_r, Vec3& Cf, Vec3& Cm) const {
  // NED body axes: u = V_x, v = V_z, w = -V_y; p = omega_x, q = omega_z, r = -omega_y.
  const double u = v_air_b.x(), v = v_air_b.z(), w = -v_air_b.y();
  const double V = v_air_b.norm();
  const double alpha = std::atan2(w, u), beta = V > 0.0 ? std::asin(std::clamp(v / V, -1.0, 1.0)) : 0.0;
  std::vector<std::pair<int, double>> in = held_;
  auto set = [&](const In& i, double x) {
    if (i.var >= 0) in.emplace_back(i.var, x * i.scale);
  };
  set(V_, V);
  set(alpha_, alpha);
  set(beta_, beta);
  set(p_, omega_b.x());
  set(q_, omega_b.z());
  set(r_, -omega_b.y());
  set(de_, delta_e);
  set(da_, delta_a);
  set(dr_, delta_r);
  const auto val = m_.evaluate(in);
  auto get = [&](int i) { return i < 0 ? 0.0 : val[static_cast<std::size_t>(i)]; };
  double CX = get(cx_), CY = get(cy_), CZ = get(cz_);
  if (cd_ >= 0 || cl_ >= 0) {
    const double CD = get(cd_), CL = get(cl_);
    const Vec3 xw = V > 0.0 ? Vec3(u, v, w) / V : Vec3(1, 0, 0);
    const Vec3 l(std::sin(alpha), 0.0, -std::cos(alpha));  // lift direction, NED body
    CX += -CD * xw.x() + CL * l.x();
    CY += -CD * xw.y();
    CZ += -CD * xw.z() + CL * l.z();
  }
  Cf = Vec3(CX, -CZ, CY);
  Cm = Vec3(get(croll_), -get(cyaw_), get(cpitch_));
}

}  // namespace fdyn
