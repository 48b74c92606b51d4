// NASA NESC six-degree-of-freedom check cases (NASA/TM-2015-218675, vol. II): each scenario in
// data/scenarios/nesc/ is flown and compared with the reference trajectories of the independent
// NASA simulations in data/nesc/reference/ (analysis/nesc_compare.hpp). Criterion: over the
// whole case, fdyn stays inside the envelope (min..max) of the references, widened by a small
// documented floor per variable where the references agree (nearly) exactly:
//  - 0.3 m in position (ECEF, altitude): the one reference that logs ECEF positions in cases
//    4 and 5 (sim_06) starts 0.204 m (0.67 ft) off its own radius + altitude (its altitude
//    agrees with fdyn to 2.4e-4 m), and in case 9 fdyn lies 0.10 m outside a 1.2 m spread,
//    independent of the step (0.1 s and 0.02 s give the same);
//  - 0.005 m/s in velocity; 3e-6 deg (0.3 m) in latitude/longitude;
//  - 0.002 deg in attitude: in case 3 (tumbling brick) fdyn's heading lies 0.0014 deg outside
//    a 0.29 deg spread, independent of the step (0.01 s and 0.0025 s);
//  - 1e-4 deg/s in body rates.
// The measured figures per case are in docs/nesc_results.md.
#include <gtest/gtest.h>

#include "fdyn/models/registry.hpp"
#include "fdyn/analysis/nesc_compare.hpp"
#include "fdyn/sim/runner.hpp"
#include "fdyn/sim/scenario.hpp"
#include "../support/test_util.hpp"

namespace fdyn {
namespace {

struct NescCase {
  const char* scenario;
  const char* reference;
};

// Floors (absolute, fdyn units) by variable group; see the file comment.
double floor_of(const NescVariable& v) {
  if (v.group == "position") return v.unit == "deg" ? 3e-6 : 0.3;  // 3e-6 deg ~ 0.3 m on the ground
  if (v.group == "altitude") return 0.3;
  if (v.group == "velocity") return v.fdyn == "V" ? -1.0 : 0.005;  // true airspeed: environment-like, reported only
  if (v.group == "attitude") return 2e-3;
  if (v.group == "rates") return 1e-4;
  return -1.0;  // environment columns: reported, not tested here
}

class NescCheckCase : public ::testing::TestWithParam<NescCase> {};

TEST_P(NescCheckCase, WithinTheReferenceSimulations) {
  const NescCase& c = GetParam();
  const Scenario s = load_scenario(test::source_path(std::string("data/scenarios/nesc/") + c.scenario));
  const RunResult r = simulate(*s.vehicle, s.environment, s.x0, s.u0, s.controllers, s.run);
  const auto refs = read_nesc_references({test::source_path(std::string("data/nesc/reference/") + c.reference)});
  const NescComparison cmp = compare_with_nesc(r.history, refs);
  int tested = 0;
  for (const auto& row : cmp.rows) {
    const double fl = floor_of(row.var);
    if (fl < 0) continue;
    ++tested;
    EXPECT_LE(row.max_outside, fl) << c.scenario << ": " << row.var.fdyn << " (" << row.var.unit
                                   << ") outside the references by " << row.max_outside << " at t = "
                                   << row.worst_time << " s (their spread " << row.max_spread << ")";
  }
  EXPECT_GE(tested, 12) << "too few variables compared";
}

INSTANTIATE_TEST_SUITE_P(
    Atmos, NescCheckCase,
    ::testing::Values(NescCase{"nesc_case01_dropped_sphere.yaml", "Atmos_01_DroppedSphere"},
                      NescCase{"nesc_case03_tumbling_brick.yaml", "Atmos_03_TumblingBrickDamping"},
                      NescCase{"nesc_case04_sphere_round_fixed.yaml", "Atmos_04_DroppedSphereRoundNonRotation"},
                      NescCase{"nesc_case05_sphere_round_rotating.yaml", "Atmos_05_DroppedSphereRoundRotation"},
                      NescCase{"nesc_case06_sphere_ellipsoid.yaml", "Atmos_06_DroppedSphereEllipsoidalNoWind"},
                      NescCase{"nesc_case07_sphere_steady_wind.yaml", "Atmos_07_DroppedSphereSteadyWind"},
                      NescCase{"nesc_case09_eastward_cannonball.yaml", "Atmos_09_EastwardCannonball"}),
    [](const auto& info) { return std::string(info.param.scenario).substr(0, 11); });

TEST(NescCompare, CliWritesTableAndFigure) {
  test::TempDir d;
  const auto run = test::run_fdyn("run '" + test::source_path("data/scenarios/nesc/nesc_case06_sphere_ellipsoid.yaml").string() +
                                  "' --out '" + (d.path() / "r").string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto cmp = test::run_fdyn("compare '" + (d.path() / "r").string() + "' '" +
                                  test::source_path("data/nesc/reference/Atmos_06_DroppedSphereEllipsoidalNoWind").string() + "'");
  ASSERT_EQ(cmp.exit_code, 0) << cmp.output;
  EXPECT_NE(cmp.output.find("altitude_msl"), std::string::npos);
  for (const char* f : {"compare.md", "compare.csv", "compare.svg"}) EXPECT_TRUE(std::filesystem::exists(d.path() / "r" / f)) << f;
  d.write("bad.csv", "time,altitudeMsl_ft\n0,1\n0.1,x\n");
  const auto bad = test::run_fdyn("compare '" + (d.path() / "r").string() + "' '" + (d.path() / "bad.csv").string() + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("bad.csv:3"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace fdyn
