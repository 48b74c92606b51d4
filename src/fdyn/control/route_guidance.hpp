#pragma once
//! Waypoint route following (lateral guidance), shared by the tiltrotor autopilot and the
//! block-diagram `route` block.
//!
//! A route is a polyline of waypoints in normal Earth axes (north, east) [m], open or closed.
//! Each leg runs from waypoint i to i+1. The next leg starts R tan(dchi/2) before the end of
//! the current one (turn anticipation; R = V^2 / (g tan(switch_bank)), dchi the course change),
//! and the course command is the leg's course plus atan(k * cross-track), which steers back
//! onto the leg (GOST: the course chi = atan2(-v_east, v_north) is positive to the left of
//! north, like the yaw angle; the cross-track is + to the right of the leg).
//! Immutable route, state outside (RouteState): many simulations may share one Route.
#include <optional>
#include <vector>

#include "fdyn/io/config.hpp"

namespace fdyn {

struct RouteWaypoint {
  double n = 0.0, e = 0.0;                       //!< [m] north, east
  std::optional<double> speed, height, nacelle;  //!< applied when the leg FROM this waypoint starts
};

struct Route {
  std::vector<RouteWaypoint> waypoints;  //!< at least 2
  bool closed = false;                   //!< after the last waypoint fly back to the first
  double switch_bank = 0.0;              //!< [rad] bank of the turn anticipation
  double gravity = 9.80665;              //!< [m/s^2]
  int legs() const { return closed ? static_cast<int>(waypoints.size()) : static_cast<int>(waypoints.size()) - 1; }
};

//! Where the aircraft is on the route: the current leg (-1 before the route starts) and the
//! time that leg started.
struct RouteState {
  int leg = -1;
  double leg_start = 0.0;  //!< [s]
};

struct RouteStep {
  bool leg_changed = false;  //!< a new leg started at this sample (apply its waypoint's values)
  double cross_track = 0.0;  //!< [m] + right of the leg
  double leg_course = 0.0;   //!< [rad] course of the current leg (GOST: + left of north)
};

//! One sample of route following at position (n, e) [m], airspeed V [m/s] and time t [s];
//! `s.leg` must be >= 0. Advances s to the next leg when the turn anticipation point is passed.
RouteStep route_step(const Route& r, double n, double e, double V, double t, RouteState& s);

//! Reads a list of at least two waypoints `[{north:, east:, speed:, height:, nacelle:}, ...]`
//! (lengths, speed, nacelle angle 0..90 deg with units); a waypoint equal to the one before (a leg
//! of zero length) is refused with the field named.
std::vector<RouteWaypoint> read_route_waypoints(const ConfigNode& list);

//! Course command [rad]: the leg course plus atan(k * cross-track), k [rad/m].
double route_course_command(const RouteStep& st, double k_cross_track);

}  // namespace fdyn
