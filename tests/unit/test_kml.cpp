// KML gx:Track export: a straight northbound leg at known speed; the when/gx:coord pairs are
// checked against the analytic positions (one degree of latitude from the WGS 84 cosine
// series, see test_acmi.cpp; tolerance 1e-5 relative).
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>

#include "fdyn/output/kml.hpp"
#include "fdyn/math/types.hpp"

namespace fdyn {
namespace {

TEST(Kml, NorthboundLegTrack) {
  History h;
  h.columns = {{"t", "s"}, {"x_g", "m"}, {"y_g", "m"}, {"z_g", "m"}};
  const double V = 50.0;  // [m/s]
  for (int i = 0; i <= 20; ++i) {
    const double t = 0.5 * i, row[] = {t, V * t, 200.0, 0.0};
    h.append(row);
  }
  KmlOptions opt;
  opt.title = "leg <north> & back";
  std::ostringstream os;
  write_kml(os, h, "leg", opt);
  const std::string s = os.str();
  EXPECT_EQ(s.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>", 0), 0u);
  EXPECT_NE(s.find("xmlns:gx=\"http://www.google.com/kml/ext/2.2\""), std::string::npos);
  EXPECT_NE(s.find("<name>leg &lt;north&gt; &amp; back</name>"), std::string::npos);
  EXPECT_NE(s.find("<altitudeMode>absolute</altitudeMode>"), std::string::npos);

  std::regex when_re("<when>([^<]+)</when>"), coord_re("<gx:coord>([-0-9.]+) ([-0-9.]+) ([-0-9.]+)</gx:coord>");
  std::vector<std::string> whens;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), when_re); it != std::sregex_iterator(); ++it)
    whens.push_back((*it)[1]);
  std::vector<std::array<double, 3>> coords;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), coord_re); it != std::sregex_iterator(); ++it)
    coords.push_back({std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3])});
  ASSERT_EQ(whens.size(), h.rows());
  ASSERT_EQ(coords.size(), h.rows());
  EXPECT_EQ(whens.front(), "2023-06-01T09:00:00.000Z");
  EXPECT_EQ(whens[3], "2023-06-01T09:00:01.500Z");
  EXPECT_EQ(whens.back(), "2023-06-01T09:00:10.000Z");
  const GeoOrigin o;
  const double p = deg2rad(o.latitude_deg);
  const double deg_lat = 111132.954 - 559.822 * std::cos(2 * p) + 1.175 * std::cos(4 * p);
  for (std::size_t i = 0; i < coords.size(); ++i) {
    EXPECT_NEAR(coords[i][0], o.longitude_deg, 1e-9);
    const double north = V * 0.5 * static_cast<double>(i);
    EXPECT_NEAR((coords[i][1] - o.latitude_deg) * deg_lat, north, 1e-5 * north + 0.01);
    EXPECT_NEAR(coords[i][2], o.altitude_m + 200.0, 1e-9);
  }
  // ground track placemark, clamped
  EXPECT_NE(s.find("<altitudeMode>clampToGround</altitudeMode>"), std::string::npos);
  EXPECT_NE(s.find("</kml>"), std::string::npos);
}

}  // namespace
}  // namespace fdyn
