#pragma once
//! The flight environment of a scenario: atmosphere, gravity and wind, on a flat,
//! non-rotating Earth (both papers). Immutable once loaded.
#include <functional>

#include "fdyn/env/atmosphere.hpp"
#include "fdyn/math/table.hpp"
#include "fdyn/math/types.hpp"

namespace fdyn {

//! Gravity: none (g = 0, for torque-free tests), constant g0, or by altitude g = g0 (R / (R + H))^2 (paper 001, eq. 8).
//! In paper 001 H is the altitude at the start of the manoeuvre (held constant through a run);
//! `hold_initial_height` selects that reading, otherwise H is the current height.
struct Gravity {
  enum class Model { none, constant, inverse_square };
  Model model = Model::constant;
  double g0 = kStandardGravity;        //!< [m/s^2]
  double earth_radius = 6356767.0;     //!< [m] R of paper 001, eq. (8)
  bool hold_initial_height = false;
  double reference_height = 0.0;       //!< [m] H0 when hold_initial_height
  double at(double height_m) const;
};
Gravity read_gravity(const ConfigNode& n);

//! Wind varying with height (a shear profile): each component of the wind velocity in the local
//! normal axes (x north, y up, z east; the air moves towards +x, +y, +z) a table in the geometric
//! height [m] (above the flat ground or the ellipsoid), linear between the points and held
//! beyond the ends; components without a table are 0.
struct WindProfile {
  Table1D north, up, east;  //!< [m/s] vs height [m]
  Vec3 at(double height_m) const;
};
//! Reads `wind_profile: {north: TABLE, east: TABLE, up: TABLE}` (at least one), each table as
//! io/table_reader.hpp reads them: {x: [heights], y: [speeds]}, [[h, w], ...] pairs, or
//! {csv: FILE, x_column: ..., y_column: ...} (CSV in m and m/s).
WindProfile read_wind_profile(const ConfigNode& n);

struct Environment {
  Atmosphere atmosphere;
  Gravity gravity;
  Vec3 wind_g = Vec3::Zero();  //!< [m/s] constant wind velocity in normal Earth axes (air moves with it)
  //! Optional time/position-varying wind added to wind_g (gusts, turbulence): v_g(t, r_g).
  //! Must be a pure function of its arguments (no hidden state) so runs stay deterministic.
  std::function<Vec3(double, const Vec3&)> wind_field;
  Vec3 wind_at(double t, const Vec3& r_g) const { return wind_field ? Vec3(wind_g + wind_field(t, r_g)) : wind_g; }
};

//! Reads {atmosphere:, gravity:, wind_g: [x, y, z] m/s, wind_profile: {...}}. All optional (ISA,
//! g0, calm); a wind profile becomes the wind_field (added to wind_g).
Environment read_environment(const ConfigNode& n);

}  // namespace fdyn
