#include "fdyn/control/route_guidance.hpp"

#include <cmath>
#include <numbers>

namespace fdyn {

std::vector<RouteWaypoint> read_route_waypoints(const ConfigNode& list) {
  std::vector<RouteWaypoint> out;
  for (const auto& e : list.items(2)) {
    if (!e.is_map()) e.fail("a waypoint {north:, east:, speed:, height:, nacelle:}");
    e.expect_keys({"north", "east", "speed", "height", "nacelle"});
    RouteWaypoint w;
    w.n = e["north"].number(Dim::length);
    w.e = e["east"].number(Dim::length);
    if (auto v = e.get("speed")) w.speed = v->non_negative(Dim::velocity);
    if (auto v = e.get("height")) w.height = v->number(Dim::length);
    if (auto v = e.get("nacelle")) w.nacelle = v->in_range(0.0, 0.5 * std::numbers::pi, Dim::angle);
    if (!out.empty() && out.back().n == w.n && out.back().e == w.e)
      e.fail("a waypoint different from the previous one (a leg of zero length)");
    out.push_back(w);
  }
  return out;
}

namespace {
double wrap_pi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

struct Leg {
  double an, ae, dn, de, len;
};
Leg leg_geometry(const Route& r, int l) {
  const int nw = static_cast<int>(r.waypoints.size());
  const auto& a = r.waypoints[static_cast<std::size_t>(l)];
  const auto& b = r.waypoints[static_cast<std::size_t>((l + 1) % nw)];
  Leg g;
  g.an = a.n, g.ae = a.e;
  g.len = std::hypot(b.n - a.n, b.e - a.e);
  g.dn = (b.n - a.n) / g.len, g.de = (b.e - a.e) / g.len;
  return g;
}
}  // namespace

RouteStep route_step(const Route& r, double n, double e, double V, double t, RouteState& s) {
  const int nleg = r.legs();
  RouteStep out;
  Leg g = leg_geometry(r, s.leg);
  const double along = (n - g.an) * g.dn + (e - g.ae) * g.de;
  if (s.leg + 1 < nleg || r.closed) {
    // Turn anticipation: start the turn R tan(dchi / 2) before the waypoint.
    const Leg g2 = leg_geometry(r, (s.leg + 1) % nleg);
    const double dchi = std::abs(wrap_pi(std::atan2(-g2.de, g2.dn) - std::atan2(-g.de, g.dn)));
    const double R = V * V / (r.gravity * std::tan(r.switch_bank));
    if (along >= g.len - R * std::tan(0.5 * dchi)) {
      s.leg = (s.leg + 1) % nleg;
      s.leg_start = t;
      out.leg_changed = true;
      g = leg_geometry(r, s.leg);
    }
  }
  out.cross_track = (n - g.an) * (-g.de) + (e - g.ae) * g.dn;
  out.leg_course = std::atan2(-g.de, g.dn);
  return out;
}

double route_course_command(const RouteStep& st, double k) { return st.leg_course + std::atan(k * st.cross_track); }

}  // namespace fdyn
