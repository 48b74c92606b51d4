// Tacview ACMI export and the flat-Earth -> geographic mapping, on known paths:
// a straight northbound leg, a 90-degree right turn, a climb.
//
// Independent truth: lengths of one degree of latitude and longitude on the WGS 84 ellipsoid
// from the standard cosine series (e.g. the "Latitude" and "Longitude" entries of the NGA /
// Wikipedia geodesy tables):
//   1 deg lat = 111132.954 - 559.822 cos 2phi + 1.175 cos 4phi  [m]
//   1 deg lon = 111412.84 cos phi - 93.5 cos 3phi + 0.118 cos 5phi  [m]
// The series are accurate to about 1 cm per degree; the tests allow 1e-5 relative.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "fdyn/output/acmi.hpp"
#include "fdyn/io/errors.hpp"
#include "fdyn/output/geodesy.hpp"
#include "fdyn/math/types.hpp"
#include "fdyn/models/registry.hpp"

namespace fdyn {
namespace {

double deg_lat_m(double phi_deg) {
  const double p = deg2rad(phi_deg);
  return 111132.954 - 559.822 * std::cos(2 * p) + 1.175 * std::cos(4 * p);
}
double deg_lon_m(double phi_deg) {
  const double p = deg2rad(phi_deg);
  return 111412.84 * std::cos(p) - 93.5 * std::cos(3 * p) + 0.118 * std::cos(5 * p);
}

History make_history(const std::vector<std::string>& names) {
  History h;
  for (const auto& n : names) h.columns.push_back({n, n == "t" ? "s" : (n.find('_') != std::string::npos ? "m" : "deg")});
  return h;
}

// Columns: t, x_g, y_g, z_g, theta, psi, gamma.
History path(const std::function<std::array<double, 7>(double)>& f, double t_end, double dt) {
  History h = make_history({"t", "x_g", "y_g", "z_g", "theta", "psi", "gamma"});
  for (double t = 0; t <= t_end + 1e-9; t += dt) {
    const auto r = f(t);
    h.append(r.data());
  }
  return h;
}

constexpr double kV = 60.0;  // [m/s] test speed

TEST(Geodesy, NorthboundLegMovesLatitudeOnly) {
  const GeoOrigin o;  // default origin (Tomilino)
  const double d = 10000.0;  // [m] north
  const GeoPoint p = geo_from_flat(o, d, 100.0, 0.0);
  EXPECT_NEAR((p.latitude_deg - o.latitude_deg) * deg_lat_m(o.latitude_deg), d, d * 1e-5);
  EXPECT_DOUBLE_EQ(p.longitude_deg, o.longitude_deg);
  EXPECT_DOUBLE_EQ(p.altitude_m, o.altitude_m + 100.0);
}

TEST(Geodesy, EastwardOffsetUsesParallelRadius) {
  for (double lat : {0.0, 30.0, 55.5683, 70.0}) {
    GeoOrigin o{lat, 10.0, 0.0};
    const double d = 5000.0;
    const GeoPoint p = geo_from_flat(o, 0.0, 0.0, d);
    EXPECT_NEAR((p.longitude_deg - 10.0) * deg_lon_m(lat), d, d * 1e-5) << "lat " << lat;
    EXPECT_DOUBLE_EQ(p.latitude_deg, lat);
  }
}

TEST(Geodesy, HeadingIsMinusPsi) {
  EXPECT_DOUBLE_EQ(heading_from_psi_deg(0.0), 0.0);
  EXPECT_DOUBLE_EQ(heading_from_psi_deg(-90.0), 90.0);   // nose right = east
  EXPECT_DOUBLE_EQ(heading_from_psi_deg(90.0), 270.0);   // GOST +psi = nose left = west
  EXPECT_DOUBLE_EQ(heading_from_psi_deg(-450.0), 90.0);
  EXPECT_DOUBLE_EQ(heading_from_psi_deg(180.0), 180.0);
  EXPECT_DOUBLE_EQ(heading_from_psi_deg(-0.0), 0.0);
}

TEST(Geodesy, RightTurnQuarterCircle) {
  // Level right turn, radius R, from heading north to heading east: x = R sin(phi),
  // z = R (1 - cos phi), psi = -phi (nose right), gamma = +20 deg (right wing down).
  const double R = 500.0, omega = kV / R, T = (kPi / 2) / omega;
  const History h = path([&](double t) {
    const double phi = omega * std::min(t, T);
    return std::array<double, 7>{t, R * std::sin(phi), 300.0, R * (1 - std::cos(phi)), 0.0, -rad2deg(phi), 20.0};
  }, T, T / 50);
  const GeoOrigin o;
  const auto tr = geo_track(h, o);
  ASSERT_EQ(tr.size(), h.rows());
  EXPECT_NEAR(tr.front().heading_deg, 0.0, 1e-9);
  EXPECT_NEAR(tr.back().heading_deg, 90.0, 1e-6);
  for (std::size_t i = 1; i < tr.size(); ++i) {
    EXPECT_GT(tr[i].heading_deg, tr[i - 1].heading_deg);  // clockwise seen from above
    EXPECT_GE(tr[i].p.longitude_deg, tr[i - 1].p.longitude_deg);  // moving east
    EXPECT_DOUBLE_EQ(tr[i].roll_deg, 20.0);
  }
  EXPECT_NEAR((tr.back().p.latitude_deg - o.latitude_deg) * deg_lat_m(o.latitude_deg), R, R * 1e-5);
  EXPECT_NEAR((tr.back().p.longitude_deg - o.longitude_deg) * deg_lon_m(o.latitude_deg), R, R * 1e-5);
  EXPECT_DOUBLE_EQ(tr.back().p.altitude_m, o.altitude_m + 300.0);
}

TEST(Geodesy, ClimbRaisesAltitudeAndPitch) {
  const double gamma_path = deg2rad(8.0);
  const History h = path([&](double t) {
    return std::array<double, 7>{t, kV * std::cos(gamma_path) * t, 50.0 + kV * std::sin(gamma_path) * t, 0.0, 10.0, 0.0, 0.0};
  }, 30.0, 1.0);
  const auto tr = geo_track(h, GeoOrigin{});
  EXPECT_NEAR(tr.back().p.altitude_m - tr.front().p.altitude_m, kV * std::sin(gamma_path) * 30.0, 1e-9);
  EXPECT_DOUBLE_EQ(tr.back().pitch_deg, 10.0);
  EXPECT_DOUBLE_EQ(tr.back().heading_deg, 0.0);
}

TEST(Geodesy, MissingColumnsAreNamed) {
  History h = make_history({"t", "z_g"});
  const double row[] = {0.0, 1.0};
  h.append(row);
  try {
    geo_track(h, GeoOrigin{});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x_g"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("y_g"), std::string::npos);
  }
}

TEST(Geodesy, IsoTime) {
  EXPECT_EQ(iso_time_plus("2023-06-01T09:00:00Z", 0.0), "2023-06-01T09:00:00.000Z");
  EXPECT_EQ(iso_time_plus("2023-06-01T09:00:00Z", 61.25), "2023-06-01T09:01:01.250Z");
  EXPECT_EQ(iso_time_plus("2023-12-31T23:59:59Z", 1.9996), "2024-01-01T00:00:01.000Z");
  EXPECT_THROW(iso_time_plus("2023-06-01 09:00", 0.0), InputError);
  EXPECT_THROW(iso_time_plus("2023-13-01T09:00:00Z", 0.0), InputError);
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

// Splits "1,T=a|b|c|d|e|f,..." into the six T= numbers.
std::array<double, 6> t_fields(const std::string& line) {
  const auto p = line.find("T=");
  std::string rest = line.substr(p + 2);
  rest = rest.substr(0, rest.find(','));
  std::array<double, 6> f{};
  std::istringstream in(rest);
  std::string cell;
  for (int i = 0; i < 6; ++i) {
    EXPECT_TRUE(static_cast<bool>(std::getline(in, cell, '|'))) << line;
    f[static_cast<std::size_t>(i)] = std::stod(cell);
  }
  EXPECT_FALSE(static_cast<bool>(std::getline(in, cell, '|'))) << "more than 6 fields: " << line;
  return f;
}

TEST(Acmi, HeaderAndObjectLinesForRightTurn) {
  const double R = 500.0, omega = kV / R, T = (kPi / 2) / omega;
  const History h = path([&](double t) {
    const double phi = omega * t;
    return std::array<double, 7>{t, R * std::sin(phi), 300.0, R * (1 - std::cos(phi)), 2.0, -rad2deg(phi), 25.0};
  }, T, T / 10);
  AcmiOptions opt;
  opt.title = "turn, right";
  std::ostringstream os;
  write_acmi(os, h, "V-22 test", "Air+Rotorcraft", opt);
  const auto L = lines(os.str());
  ASSERT_GE(L.size(), 7u);
  EXPECT_EQ(L[0], "FileType=text/acmi/tacview");
  EXPECT_EQ(L[1], "FileVersion=2.2");
  EXPECT_EQ(L[2], "0,ReferenceTime=2023-06-01T09:00:00Z");
  EXPECT_EQ(L[3], "0,ReferenceLongitude=38.0867000");
  EXPECT_EQ(L[4], "0,ReferenceLatitude=55.5683000");
  EXPECT_EQ(L[6], "0,Title=turn\\, right");  // commas escaped
  // frames: "#t" then the object line
  std::vector<std::string> obj;
  int frames = 0;
  for (std::size_t i = 7; i < L.size(); ++i) {
    if (L[i][0] == '#') {
      ++frames;
      continue;
    }
    obj.push_back(L[i]);
  }
  EXPECT_EQ(frames, static_cast<int>(h.rows()));
  ASSERT_EQ(obj.size(), h.rows());
  EXPECT_NE(obj[0].find(",Type=Air+Rotorcraft,Name=V-22 test,Color=Blue"), std::string::npos) << obj[0];
  EXPECT_EQ(obj[1].find("Type="), std::string::npos);  // only on the first line
  EXPECT_EQ(L[7], "#0.000");
  const auto first = t_fields(obj.front()), last = t_fields(obj.back());
  EXPECT_NEAR(first[0], 0.0, 1e-12);  // relative to the reference point
  EXPECT_NEAR(first[1], 0.0, 1e-12);
  EXPECT_NEAR(first[2], 150.0 + 300.0, 1e-9);
  EXPECT_NEAR(first[3], 25.0, 1e-9);   // roll right positive
  EXPECT_NEAR(first[4], 2.0, 1e-9);    // pitch
  EXPECT_NEAR(first[5], 0.0, 1e-9);    // heading north
  EXPECT_NEAR(last[5], 90.0, 0.01);    // heading east after the right turn
  EXPECT_NEAR(last[0] * deg_lon_m(55.5683), R, 0.02);  // 7 decimals: ~1 cm
  EXPECT_NEAR(last[1] * deg_lat_m(55.5683), R, 0.02);
}

TEST(Acmi, SeveralObjectsInTimeOrder) {
  const History a = path([](double t) { return std::array<double, 7>{t, kV * t, 100, 0, 0, 0, 0}; }, 2.0, 1.0);
  const History b = path([](double t) { return std::array<double, 7>{t, 0, 100, kV * t, 0, -90, 0}; }, 2.5, 0.5);
  std::ostringstream os;
  write_acmi(os, {AcmiObject{"a", &a, "Air+FixedWing", "Blue"}, AcmiObject{"b", &b, "Air+FixedWing", "Red"}}, AcmiOptions{});
  double last = -1;
  int objects_a = 0, objects_b = 0;
  for (const auto& l : lines(os.str())) {
    if (l[0] == '#') {
      const double t = std::stod(l.substr(1));
      EXPECT_GT(t, last);
      last = t;
    }
    if (l.rfind("1,T=", 0) == 0) ++objects_a;
    if (l.rfind("2,T=", 0) == 0) ++objects_b;
  }
  EXPECT_EQ(objects_a, 3);
  EXPECT_EQ(objects_b, 6);
  EXPECT_DOUBLE_EQ(last, 2.5);
}

TEST(Acmi, TypeForVehicle) {  // the 3D model comes from the vehicle type's kit
  EXPECT_STREQ(model_registry().find("tiltrotor")->acmi_model, "Air+Rotorcraft");
  EXPECT_STREQ(model_registry().find("high_alpha_longitudinal")->acmi_model, "Air+FixedWing");
  EXPECT_STREQ(model_registry().find("rigid_body")->acmi_model, "Air+FixedWing");
}

TEST(Acmi, BadReferenceTimeIsRejected) {
  const History a = path([](double t) { return std::array<double, 7>{t, 0, 0, 0, 0, 0, 0}; }, 1.0, 1.0);
  AcmiOptions opt;
  opt.reference_time = "yesterday";
  std::ostringstream os;
  EXPECT_THROW(write_acmi(os, a, "x", "Air+FixedWing", opt), InputError);
}

}  // namespace
}  // namespace fdyn
