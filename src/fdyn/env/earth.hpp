#pragma once
//! Earth models for Earth-centred flight: shape (flat, sphere, WGS-84 ellipsoid), rotation and
//! gravitation (inverse square or J2), and the exact geodetic <-> Earth-centred Earth-fixed
//! (ECEF) conversions. Immutable once loaded.
//!
//! Frames:
//!  - ECEF: origin at the Earth's centre, X through (lat 0, lon 0), Z through the north pole,
//!    Y completing the right-handed set; rotates with the Earth at omega about Z.
//!  - local normal axes at a point (GOST): x north, y up (along the ellipsoid normal), z east.
//!  - NED: north, east, down (the axes NASA's check cases log their velocities in).
//!
//! Constants: WGS-84 (NIMA TR8350.2, 3rd ed., 2000): a = 6378137 m, f = 1/298.257223563,
//! GM = 3.986004418e14 m^3/s^2, omega = 7.292115e-5 rad/s, J2 = -sqrt(5) C20bar
//! = 1.08262998905e-3 (C20bar = -0.484166774985e-3).
#include <optional>

#include "fdyn/io/config.hpp"
#include "fdyn/math/types.hpp"

namespace fdyn {

inline constexpr double kWgs84SemiMajor = 6378137.0;                  //!< [m]
inline constexpr double kWgs84Flattening = 1.0 / 298.257223563;       //!< [1]
inline constexpr double kWgs84Gm = 3.986004418e14;                    //!< [m^3/s^2]
inline constexpr double kWgs84RotationRate = 7.292115e-5;             //!< [rad/s]
inline constexpr double kWgs84J2 = 1.08262998905e-3;                  //!< [1]

struct Geodetic {
  double latitude = 0.0;   //!< [rad] geodetic, north positive
  double longitude = 0.0;  //!< [rad] east positive
  double altitude = 0.0;   //!< [m] height above the ellipsoid (sphere) along its normal
};

struct Earth {
  enum class Shape { flat, sphere, ellipsoid };
  enum class Gravitation { inverse_square, j2 };
  Shape shape = Shape::flat;
  Gravitation gravity_model = Gravitation::inverse_square;
  double semi_major = kWgs84SemiMajor;   //!< [m] a (sphere: its radius)
  double flattening = 0.0;               //!< [1] f (0 for a sphere)
  double gm = kWgs84Gm;                  //!< [m^3/s^2]
  double j2 = kWgs84J2;                  //!< [1] used by Gravitation::j2
  double rotation_rate = 0.0;            //!< [rad/s] omega about ECEF Z

  bool round() const { return shape != Shape::flat; }
  double e2() const { return flattening * (2.0 - flattening); }  //!< first eccentricity squared
  Vec3 omega_e() const { return Vec3(0.0, 0.0, rotation_rate); }  //!< [rad/s] Earth rate, ECEF axes

  //! The WGS-84 rotating ellipsoid with J2 gravitation.
  static Earth wgs84();

  Vec3 ecef_from_geodetic(const Geodetic& g) const;
  //! Exact inverse (Newton iteration on the latitude to machine precision; valid from the
  //! centre-excluded interior to far above the surface).
  Geodetic geodetic_from_ecef(const Vec3& r_e) const;
  //! Gravitational acceleration (attraction only, no centrifugal term) at r_e, ECEF axes [m/s^2].
  Vec3 gravitation(const Vec3& r_e) const;
  //! Gravity (gravitation + centrifugal) at r_e, ECEF axes [m/s^2].
  Vec3 gravity(const Vec3& r_e) const;
};

//! Rotation from ECEF to local normal axes (x north, y up, z east) at a geodetic point:
//! v_local = C * v_ecef.
Mat3 C_local_from_ecef(double latitude, double longitude);

//! Reads `earth: flat | sphere | sphere_rotating | wgs84` or
//! `earth: {shape: flat|sphere|ellipsoid, rotating: bool, gravity: inverse_square|j2, radius:,
//!  flattening:, gm:, j2:, rotation_rate:}`.
Earth read_earth(const ConfigNode& n);

}  // namespace fdyn
