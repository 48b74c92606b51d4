//! Staleness of the generated conversion-corridor figures of docs/trim-linearize.md (between the
//! TRIM-MAP markers, scripts/trim_map_docs.py from `fdyn trim-map`): the printed power required
//! in helicopter mode (hover, 30, 60 m/s) and airplane mode (40, 100 m/s) against trim_tiltrotor
//! solved here (revolution-average rotors, sea level ISA, level flight). Tolerance: 0.5 kW (the
//! figures are printed to 1 kW) + 0.5 %; a model change that moves them fails until the script is
//! run again.
#include "fdyn/build_info.hpp"
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "fdyn/models/tiltrotor/tiltrotor_trim.hpp"
#include "../support/tiltrotor_fixture.hpp"

namespace fdyn {
namespace {

TEST(TrimMapDocs, PowerFiguresMatchTheTrim) {
  std::ifstream f(std::filesystem::path(FDYN_SOURCE_DIR) / "docs/trim-linearize.md");
  const std::string text((std::istreambuf_iterator<char>(f)), {});
  const auto a = text.find("<!-- TRIM-MAP -->"), b = text.find("<!-- /TRIM-MAP -->");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  const std::string block = text.substr(a, b - a);
  struct P { double V, delta_deg; };
  int checked = 0;
  for (const P p : {P{0, 90}, P{30, 90}, P{60, 90}, P{40, 0}, P{100, 0}}) {
    SCOPED_TRACE("V " + std::to_string(p.V) + " m/s, delta " + std::to_string(p.delta_deg) + " deg");
    // "...: 0: 422 / –; 10: 378 / –; ... 40: 151 / 131; ..." -> helicopter / airplane column
    std::smatch m;
    const std::regex re("[:;] " + std::to_string(static_cast<int>(p.V)) + ": ([0-9–]+) / ([0-9–]+)");
    ASSERT_TRUE(std::regex_search(block, m, re)) << "no power figure for this speed in docs/trim-linearize.md";
    const std::string cell = p.delta_deg > 45 ? m[1].str() : m[2].str();
    ASSERT_NE(cell, "–");
    TiltrotorTrimSpec s;
    s.airspeed = p.V;
    s.delta = deg2rad(p.delta_deg);
    const auto r = trim_tiltrotor(test::tiltrotor_averaged(), Environment{}, s);
    ASSERT_TRUE(r.within_limits) << r.message;
    const double kw = r.power_required / 1e3;
    EXPECT_NEAR(std::stod(cell), kw, 0.5 + 0.005 * kw) << "docs/trim-linearize.md is stale (run scripts/trim_map_docs.py)";
    ++checked;
  }
  EXPECT_EQ(checked, 5);
}

}  // namespace
}  // namespace fdyn
