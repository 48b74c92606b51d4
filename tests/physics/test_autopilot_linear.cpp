//! Closed-loop linear analysis of the tiltrotor autopilot (control/autopilot_analysis.*) at the
//! design points (control/autopilot_design_points.*): linearized aircraft (revolution-average
//! rotors) + Pade sensors (eq. 42) + the linearized law + actuators (eq. 41).
//! Truth: closed-loop stability = all eigenvalues in the left half-plane; design goals
//! gain margin >= 6 dB and phase margin >= 45 deg for every loop broken at an actuator input.
#include "fdyn/build_info.hpp"
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "fdyn/models/tiltrotor/autopilot_analysis.hpp"
#include "fdyn/models/tiltrotor/autopilot_design_points.hpp"
#include "fdyn/models/tiltrotor/tiltrotor_trim.hpp"
#include "../support/tiltrotor_fixture.hpp"

namespace fdyn {
namespace {

const std::filesystem::path kRoot = std::filesystem::path(FDYN_SOURCE_DIR);

const TiltrotorVehicle& averaged() { return test::tiltrotor_averaged(); }

//! Rows of the generated margins tables of docs/autopilot.md (between the MARGINS markers,
//! build/bench/autopilot_design): cells of each table row, split at '|', trimmed.
std::vector<std::vector<std::string>> documented_margin_rows() {
  std::ifstream f(kRoot / "docs/autopilot.md");
  const std::string text((std::istreambuf_iterator<char>(f)), {});
  const auto a = text.find("<!-- MARGINS -->"), b = text.find("<!-- /MARGINS -->");
  std::vector<std::vector<std::string>> rows;
  if (a == std::string::npos || b == std::string::npos) return rows;
  std::istringstream in(text.substr(a, b - a));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] != '|') continue;
    std::vector<std::string> cells;
    std::istringstream ls(line.substr(1));
    for (std::string c; std::getline(ls, c, '|');) {
      const auto i = c.find_first_not_of(' '), j = c.find_last_not_of(' ');
      cells.push_back(i == std::string::npos ? "" : c.substr(i, j - i + 1));
    }
    rows.push_back(cells);
  }
  return rows;
}

TEST(AutopilotLinear, ClosedLoopStableWithMarginsAtAllDesignPoints) {
  const Environment env;
  const AutopilotParams p =
      read_autopilot_params(ConfigNode::load_file(kRoot / "data/controllers/tiltrotor_autopilot.yaml"), averaged());
  for (const auto& dp : autopilot_design_points()) {
    SCOPED_TRACE(dp.name);
    const DesignPointTrim t = trim_design_point(averaged(), env, dp);
    ASSERT_TRUE(t.converged);
    AutopilotAnalysisOptions o;
    o.n_omega = 600;
    if (dp.hover) o.frozen_states = {"azimuth"};
    const AutopilotLinearResult r = analyze_autopilot(averaged(), env, p, t.refs, t.x, t.u, o);
    EXPECT_LT(r.max_real, -0.01);
    // Staleness of the docs' margins tables (regenerate with build/bench/autopilot_design): the
    // largest real part within 5e-4 1/s (printed to 1e-4), each loop's phase margin within 2 deg
    // (the bench's frequency grid differs from this test's).
    bool documented = false;
    for (const auto& row : documented_margin_rows()) {
      if (row.size() == 2 && row[0] == dp.name) {
        documented = true;
        EXPECT_NEAR(std::stod(row[1]), r.max_real, 5e-4) << "docs/autopilot.md margins table is stale";
      }
      if (row.size() == 7 && row[0] == dp.name) {
        for (const auto& m : r.margins) {
          if (m.active && m.effector == row[1]) {
            EXPECT_NEAR(std::stod(row[4]), m.phase_margin_deg, 2.0)
                << m.effector << ": docs/autopilot.md margins table is stale";
          }
        }
      }
    }
    EXPECT_TRUE(documented) << dp.name << " not in the margins table of docs/autopilot.md";
    int active = 0;
    for (const auto& m : r.margins) {
      if (!m.active) continue;
      ++active;
      SCOPED_TRACE(m.effector);
      EXPECT_GE(m.phase_margin_deg, 45.0);
      if (m.phase_crossover > 0) {
        EXPECT_GE(std::abs(m.gain_margin_db), 6.0);
      }
    }
    EXPECT_GE(active, 3);
  }
}

TEST(AutopilotLinear, UncontrolledAircraftIsUnstableInHover) {
  // The test must be able to fail: with all gains zero the hovering aircraft has the usual
  // unstable (or neutral) hover modes, so the largest real part is >= 0.
  const Environment env;
  AutopilotParams p =
      read_autopilot_params(ConfigNode::load_file(kRoot / "data/controllers/tiltrotor_autopilot.yaml"), averaged());
  for (auto& g : p.gain) g = Table1D({0.0, 1.0}, {0.0, 0.0});
  const auto dp = autopilot_design_points().front();
  const DesignPointTrim t = trim_design_point(averaged(), env, dp);
  AutopilotAnalysisOptions o;
  o.n_omega = 50;
  o.frozen_states = {"azimuth"};
  const AutopilotLinearResult r = analyze_autopilot(averaged(), env, p, t.refs, t.x, t.u, o);
  EXPECT_GE(r.max_real, -1e-6);
}

}  // namespace
}  // namespace fdyn
