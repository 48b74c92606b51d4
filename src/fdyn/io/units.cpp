#include "fdyn/io/units.hpp"

#include <array>
#include <utility>

#include "fdyn/math/types.hpp"

namespace fdyn {

namespace {
struct UnitEntry {
  Dim dim;
  std::string_view name;
  double to_si;
};
// The first entry of each dimension is its default unit in files.
constexpr double kFt = 0.3048;
constexpr std::array kUnits = {
    UnitEntry{Dim::none, "1", 1.0},
    UnitEntry{Dim::none, "%", 0.01},
    UnitEntry{Dim::length, "m", 1.0},
    UnitEntry{Dim::length, "km", 1000.0},
    UnitEntry{Dim::length, "cm", 0.01},
    UnitEntry{Dim::length, "mm", 0.001},
    UnitEntry{Dim::length, "ft", kFt},
    UnitEntry{Dim::length, "nmi", 1852.0},
    UnitEntry{Dim::area, "m^2", 1.0},
    UnitEntry{Dim::area, "ft^2", kFt * kFt},
    UnitEntry{Dim::volume, "m^3", 1.0},
    UnitEntry{Dim::mass, "kg", 1.0},
    UnitEntry{Dim::mass, "t", 1000.0},
    UnitEntry{Dim::mass, "lb", 0.45359237},
    UnitEntry{Dim::mass, "slug", 0.45359237 * kStandardGravity / kFt},  // 1 lbf s^2/ft
    UnitEntry{Dim::time, "s", 1.0},
    UnitEntry{Dim::time, "ms", 1e-3},
    UnitEntry{Dim::time, "min", 60.0},
    UnitEntry{Dim::time, "h", 3600.0},
    UnitEntry{Dim::velocity, "m/s", 1.0},
    UnitEntry{Dim::velocity, "km/h", 1.0 / 3.6},
    UnitEntry{Dim::velocity, "kt", 1852.0 / 3600.0},
    UnitEntry{Dim::velocity, "ft/s", kFt},
    UnitEntry{Dim::velocity, "ft/min", kFt / 60.0},
    UnitEntry{Dim::acceleration, "m/s^2", 1.0},
    UnitEntry{Dim::acceleration, "g", kStandardGravity},
    UnitEntry{Dim::angle, "deg", kDegToRad},
    UnitEntry{Dim::angle, "rad", 1.0},
    UnitEntry{Dim::angular_rate, "deg/s", kDegToRad},
    UnitEntry{Dim::angular_rate, "rad/s", 1.0},
    UnitEntry{Dim::rotor_speed, "rad/s", 1.0},
    UnitEntry{Dim::rotor_speed, "rpm", 2.0 * kPi / 60.0},
    UnitEntry{Dim::frequency, "Hz", 1.0},
    UnitEntry{Dim::force, "N", 1.0},
    UnitEntry{Dim::force, "kN", 1000.0},
    UnitEntry{Dim::force, "kgf", kStandardGravity},
    UnitEntry{Dim::moment, "N m", 1.0},
    UnitEntry{Dim::moment, "N*m", 1.0},
    UnitEntry{Dim::power, "W", 1.0},
    UnitEntry{Dim::power, "kW", 1000.0},
    UnitEntry{Dim::power, "hp", 745.69987158227022},
    UnitEntry{Dim::inertia, "kg m^2", 1.0},
    UnitEntry{Dim::inertia, "kg*m^2", 1.0},
    UnitEntry{Dim::inertia, "slug ft^2", 0.45359237 * kStandardGravity * kFt},
    UnitEntry{Dim::density, "kg/m^3", 1.0},
    UnitEntry{Dim::pressure, "Pa", 1.0},
    UnitEntry{Dim::pressure, "kPa", 1000.0},
    UnitEntry{Dim::pressure, "hPa", 100.0},
    UnitEntry{Dim::temperature, "K", 1.0},
    UnitEntry{Dim::mass_per_length, "kg/m", 1.0},
};
}  // namespace

std::string_view default_unit(Dim d) {
  for (const auto& u : kUnits)
    if (u.dim == d) return u.name;
  return "1";
}

std::optional<double> unit_factor(Dim d, std::string_view unit) {
  for (const auto& u : kUnits)
    if (u.dim == d && u.name == unit) return u.to_si;
  return std::nullopt;
}

std::string accepted_units(Dim d) {
  std::string s;
  for (const auto& u : kUnits) {
    if (u.dim != d) continue;
    if (!s.empty()) s += ", ";
    s += u.name;
  }
  return s;
}

}  // namespace fdyn
