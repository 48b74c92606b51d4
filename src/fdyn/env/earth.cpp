#include "fdyn/env/earth.hpp"

#include <cmath>

namespace fdyn {

Earth Earth::wgs84() {
  Earth e;
  e.shape = Shape::ellipsoid;
  e.gravity_model = Gravitation::j2;
  e.flattening = kWgs84Flattening;
  e.rotation_rate = kWgs84RotationRate;
  return e;
}

Vec3 Earth::ecef_from_geodetic(const Geodetic& g) const {
  const double sl = std::sin(g.latitude), cl = std::cos(g.latitude);
  const double N = semi_major / std::sqrt(1.0 - e2() * sl * sl);  // prime-vertical radius of curvature
  return Vec3((N + g.altitude) * cl * std::cos(g.longitude), (N + g.altitude) * cl * std::sin(g.longitude),
              (N * (1.0 - e2()) + g.altitude) * sl);
}

Geodetic Earth::geodetic_from_ecef(const Vec3& r) const {
  Geodetic g;
  const double p = std::hypot(r.x(), r.y());
  g.longitude = (p > 0.0) ? std::atan2(r.y(), r.x()) : 0.0;
  const double ee = e2();
  if (ee == 0.0) {
    g.latitude = std::atan2(r.z(), p);
    g.altitude = r.norm() - semi_major;
    return g;
  }
  // Solve for the latitude by Newton's method on
  //   f(phi) = p sin(phi) - z cos(phi) - e2 N(phi) sin(phi) cos(phi) = 0,
  // which is the condition that the point lies on the normal through the ellipsoid point at phi.
  double phi = std::atan2(r.z(), p * (1.0 - ee));  // start: the geodetic latitude of a surface point
  for (int it = 0; it < 20; ++it) {
    const double s = std::sin(phi), c = std::cos(phi);
    const double w2 = 1.0 - ee * s * s;
    const double N = semi_major / std::sqrt(w2);
    const double f = p * s - r.z() * c - ee * N * s * c;
    // d/dphi of e2 N s c = e2 N [(c^2 - s^2) + e2 s^2 c^2 / w2]
    const double df = p * c + r.z() * s - ee * N * ((c * c - s * s) + ee * s * s * c * c / w2);
    const double step = f / df;
    phi -= step;
    if (std::abs(step) < 1e-15) break;
  }
  g.latitude = phi;
  const double s = std::sin(phi), c = std::cos(phi);
  const double N = semi_major / std::sqrt(1.0 - ee * s * s);
  // Height along the normal; the form chosen by latitude avoids dividing by a small cosine.
  g.altitude = (std::abs(c) > 0.5) ? p / c - N : r.z() / s - N * (1.0 - ee);
  return g;
}

Vec3 Earth::gravitation(const Vec3& r) const {
  const double r2 = r.squaredNorm(), rn = std::sqrt(r2);
  const double k = -gm / (r2 * rn);
  if (gravity_model == Gravitation::inverse_square) return k * r;
  // Zonal J2 term of the geopotential U = GM/r [1 - J2 (a/r)^2 (3 sin^2(lat_c) - 1)/2].
  const double zr2 = r.z() * r.z() / r2;
  const double c = 1.5 * j2 * semi_major * semi_major / r2;
  return Vec3(k * r.x() * (1.0 - c * (5.0 * zr2 - 1.0)), k * r.y() * (1.0 - c * (5.0 * zr2 - 1.0)),
              k * r.z() * (1.0 - c * (5.0 * zr2 - 3.0)));
}

Vec3 Earth::gravity(const Vec3& r) const {
  const Vec3 w = omega_e();
  return gravitation(r) - w.cross(w.cross(r));
}

Mat3 C_local_from_ecef(double lat, double lon) {
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  Mat3 C;
  C << -sl * co, -sl * so, cl,  // north
      cl * co, cl * so, sl,     // up
      -so, co, 0.0;             // east
  return C;
}

Earth read_earth(const ConfigNode& n) {
  Earth e;
  if (n.is_scalar()) {
    const std::string m = n.choice({"flat", "sphere", "sphere_rotating", "wgs84"});
    if (m == "flat") return e;
    if (m == "wgs84") return Earth::wgs84();
    e.shape = Earth::Shape::sphere;
    if (m == "sphere_rotating") e.rotation_rate = kWgs84RotationRate;
    return e;
  }
  n.expect_keys({"shape", "rotating", "gravity", "radius", "flattening", "gm", "j2", "rotation_rate"});
  const std::string shape = n["shape"].choice({"flat", "sphere", "ellipsoid"});
  if (shape == "flat") return e;
  if (shape == "ellipsoid") {
    e = Earth::wgs84();
    if (auto f = n.get("flattening")) {
      e.flattening = f->number();
      if (!(e.flattening >= 0.0 && e.flattening < 0.1)) f->fail("a flattening in [0, 0.1)");
    }
  } else {
    e.shape = Earth::Shape::sphere;
    e.flattening = 0.0;
    e.gravity_model = Earth::Gravitation::inverse_square;
  }
  if (auto r = n.get("radius")) e.semi_major = r->positive(Dim::length);
  if (auto g = n.get("gm")) e.gm = g->positive();
  if (auto j = n.get("j2")) e.j2 = j->number();
  if (auto g = n.get("gravity"))
    e.gravity_model = g->choice({"inverse_square", "j2"}) == "j2" ? Earth::Gravitation::j2
                                                                : Earth::Gravitation::inverse_square;
  const bool rotating = n.has("rotating") ? n["rotating"].boolean() : true;
  e.rotation_rate = rotating ? kWgs84RotationRate : 0.0;
  if (auto w = n.get("rotation_rate")) {
    if (!rotating) w->fail("no rotation_rate with rotating: false");
    e.rotation_rate = w->number(Dim::angular_rate);
  }
  return e;
}

}  // namespace fdyn
