// NASA NESC six-degree-of-freedom check cases (NASA/TM-2015-218675, vol. II): each scenario in
// data/scenarios/nesc/ is flown and compared with the reference trajectories of the independent
// NASA simulations in data/nesc/reference/ (analysis/nesc_compare.hpp). Criterion: over the
// whole case, fdyn stays inside the envelope (min..max) of the references, widened by a
// tolerance per case and variable stated with its reason in data/nesc/tolerances.csv (a
// round-off default per variable group, and larger values only where a case needs them).
// The measured figures per case are in docs/nesc_results.md.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "fdyn/models/registry.hpp"
#include "fdyn/analysis/nesc_compare.hpp"
#include "fdyn/analysis/trim_spec.hpp"
#include "fdyn/sim/runner.hpp"
#include "fdyn/sim/scenario.hpp"
#include "../support/test_util.hpp"

namespace fdyn {
namespace {

struct NescCase {
  const char* scenario;
  const char* reference;
};

// data/nesc/tolerances.csv: scope (default or scenario name), variable (group for defaults),
// tolerance, unit, reason.
struct Tolerances {
  std::map<std::string, double> by_key;  // "scope/variable"
  static Tolerances load() {
    Tolerances t;
    std::ifstream in(test::source_path("data/nesc/tolerances.csv"));
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::vector<std::string> f;
      std::size_t p = 0;
      for (int k = 0; k < 4; ++k) {
        const std::size_t q = line.find(',', p);
        f.push_back(line.substr(p, q - p));
        p = q == std::string::npos ? line.size() : q + 1;
      }
      EXPECT_FALSE(line.substr(p).empty()) << "tolerance without a reason: " << line;
      t.by_key[f[0] + "/" + f[1]] = std::stod(f[2]);
    }
    return t;
  }
  // The tolerance of a variable in a case; < 0: not tested (environment columns, airspeed).
  double of(const std::string& scenario, const NescVariable& v) const {
    if (auto it = by_key.find(scenario + "/" + v.fdyn); it != by_key.end()) return it->second;
    std::string group = v.group;
    if (group == "altitude" || (group == "position" && v.unit != "deg")) group = "position";
    else if (group == "position") group = "latlon";
    if (v.fdyn == "V") return -1.0;  // true airspeed: environment-like, reported only
    if (auto it = by_key.find("default/" + group); it != by_key.end()) return it->second;
    return -1.0;
  }
};

class NescCheckCase : public ::testing::TestWithParam<NescCase> {};

TEST_P(NescCheckCase, WithinTheReferenceSimulations) {
  const NescCase& c = GetParam();
  const Scenario s = load_scenario(test::source_path(std::string("data/scenarios/nesc/") + c.scenario));
  const RunResult r = simulate(*s.vehicle, s.environment, s.x0, s.u0, s.controllers, s.run);
  const auto refs = read_nesc_references({test::source_path(std::string("data/nesc/reference/") + c.reference)});
  const NescComparison cmp = compare_with_nesc(r.history, refs);
  static const Tolerances tol = Tolerances::load();
  const std::string name = std::filesystem::path(c.scenario).stem().string();
  int tested = 0;
  for (const auto& row : cmp.rows) {
    const double fl = tol.of(name, row.var);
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
                      NescCase{"nesc_case02_tumbling_brick_no_damping.yaml", "Atmos_02_TumblingBrickNoDamping"},
                      NescCase{"nesc_case03_tumbling_brick.yaml", "Atmos_03_TumblingBrickDamping"},
                      NescCase{"nesc_case04_sphere_round_fixed.yaml", "Atmos_04_DroppedSphereRoundNonRotation"},
                      NescCase{"nesc_case05_sphere_round_rotating.yaml", "Atmos_05_DroppedSphereRoundRotation"},
                      NescCase{"nesc_case06_sphere_ellipsoid.yaml", "Atmos_06_DroppedSphereEllipsoidalNoWind"},
                      NescCase{"nesc_case07_sphere_steady_wind.yaml", "Atmos_07_DroppedSphereSteadyWind"},
                      NescCase{"nesc_case08_sphere_wind_shear.yaml", "Atmos_08_DroppedSphere2DWindShear"},
                      NescCase{"nesc_case09_eastward_cannonball.yaml", "Atmos_09_EastwardCannonball"},
                      NescCase{"nesc_case10_northward_cannonball.yaml", "Atmos_10_NorthwardCannonball"},
                      NescCase{"nesc_case11_f16_trimmed_flight.yaml", "Atmos_11_TrimCheckSubsonicF16"}),
    [](const auto& info) { return std::string(info.param.scenario).substr(0, 11); });

// Case 11, the trim. (1) The round-Earth trim of the scenario (steady level flight relative to
// the local axes, wings level, aileron and rudder 0, as the case trims) against the pitch the
// NASA simulations start from: sim_04 2.638726 deg, sim_05 2.638926 deg (their t = 0 rows);
// tolerance 0.001 deg. (2) The same condition over a flat Earth with standard gravity against
// NASA's published design trim of the F-16 package (F16_control.dml: designAngleOfAttack
// 2.653814 deg, trimmedPilotControl_throttle 0.1390191, trimmedPilotControl_long 0.1296382, i.e.
// elevator -25 x 0.1296382 = -3.240956 deg), stated for "10 000 ft, Mach 0.5" (mass and gravity
// not stated): tolerances 0.002 deg, 2e-5, 0.002 deg. The round Earth lowers the trim alpha by
// 0.015 deg (Eotvos effect, curvature of the path, centrifugal relief of gravity).
TEST(NescCase11, TrimMatchesTheNasaTrim) {
  const Scenario s = load_scenario(test::source_path("data/scenarios/nesc/nesc_case11_f16_trimmed_flight.yaml"));
  Vec y(static_cast<Eigen::Index>(s.vehicle->outputs().size()));
  s.vehicle->output(0.0, s.x0, s.u0, s.environment, y);
  auto out = [&](const char* n) {
    for (std::size_t i = 0; i < s.vehicle->outputs().size(); ++i)
      if (s.vehicle->outputs()[i].name == n) return y[static_cast<Eigen::Index>(i)];
    ADD_FAILURE() << "no output " << n;
    return 0.0;
  };
  EXPECT_NEAR(out("theta"), 0.5 * (2.638726 + 2.638926), 0.001);
  EXPECT_NEAR(out("gamma"), 0.0, 1e-9);
  EXPECT_NEAR(out("heading"), 45.0, 1e-9);
  EXPECT_NEAR(out("V"), 565.685425 * 0.3048, 1e-6);  // 335.15 KTAS
  EXPECT_NEAR(out("altitude_msl"), 10013 * 0.3048, 1e-6);
  EXPECT_NEAR(out("V_down"), 0.0, 1e-9);

  const VehiclePtr flat = load_vehicle(test::source_path("data/vehicles/nesc/f16.yaml"));
  const ConfigNode cond =
      ConfigNode::parse_string("{speed: 565.685425 ft/s, height: 10013 ft, heading: -45 deg, lateral: fixed}", "case 11");
  const VehicleTrim t = trim_specification(*flat).trim(*flat, Environment{}, cond, TrimRequest{});
  ASSERT_TRUE(t.within_limits) << t.message;
  EXPECT_NEAR(t.json["flight"]["alpha_deg"].get<double>(), 2.653814, 0.002);
  EXPECT_NEAR(t.u[0], 0.1390191, 2e-5);
  EXPECT_NEAR(rad2deg(t.u[1]), -25.0 * 0.1296382, 0.002);
  EXPECT_GT(t.json["flight"]["alpha_deg"].get<double>() - out("theta"), 0.01);  // the round-Earth relief
}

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
