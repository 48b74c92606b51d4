// `fdyn run --set FIELD=VALUE` (and `fdyn batch --set`): a field changed on the command line is validated like the file's
// own value, recorded in summary.json, and a bad setting exits 2 naming the setting (no output).
#include "fdyn/test_paths.hpp"
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/test_util.hpp"
#include "fdyn/io/errors.hpp"
#include "fdyn/io/overrides.hpp"

using namespace fdyn;
using namespace fdyn::test;

namespace {
const char* kBall = "type: rigid_body\nmass_properties: {mass: 5, inertia: {Ixx: 0.02, Iyy: 0.02, Izz: 0.02}}\n";
const char* kDrop =
    "vehicle: ball.yaml\nduration: 2\noutput_rate: 10\nintegrator: {method: rk4, step: 0.01}\n"
    "initial: {position_g: [0, 100, 0]}\nmetrics:\n  - {name: h, of: y_g, stat: final}\n";
}  // namespace

TEST(RunSettings, ParseSettingSplitsAtTheFirstEqualsSign) {
  const auto [path, v] = parse_setting("initial.position_g=[0, 500, 0]");
  EXPECT_EQ(path, "initial.position_g");
  ASSERT_TRUE(v.IsSequence());
  EXPECT_EQ(v.size(), 3u);
  EXPECT_EQ(parse_setting("description=a=b").second.as<std::string>(), "a=b");
  EXPECT_THROW(parse_setting("duration"), InputError);
  EXPECT_THROW(parse_setting("=3"), InputError);
  EXPECT_THROW(parse_setting("duration="), InputError);
  EXPECT_THROW(parse_setting("duration=[1,"), InputError);
}

// Free fall from 100 m without drag for 2 s, then 3 s (set on the command line): the final height
// is 100 - g t^2 / 2 (standard gravity 9.80665 m/s^2; RK4 is exact for this quadratic, 1e-9 m).
TEST(RunSettings, ChangesTheRunAndIsRecorded) {
  TempDir d;
  d.write("ball.yaml", kBall);
  const auto sc = d.write("drop.yaml", kDrop);
  const auto out = d.path() / "out";
  const CliResult r = run_fdyn("run '" + sc.string() + "' --out '" + out.string() + "' -q --set duration=3 --set integrator.step=0.005");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_NEAR(j["metrics"]["h"]["value"].get<double>(), 100.0 - 0.5 * 9.80665 * 9.0, 1e-6);
  EXPECT_EQ(j["steps"].get<long>(), 600);
  EXPECT_DOUBLE_EQ(j["integrator_step_s"].get<double>(), 0.005);
  ASSERT_EQ(j["settings"].size(), 2u);
  EXPECT_EQ(j["settings"][1].get<std::string>(), "integrator.step=0.005");
}

TEST(RunSettings, BadSettingsExitTwoNamingTheFieldAndWriteNothing) {
  TempDir d;
  d.write("ball.yaml", kBall);
  const auto sc = d.write("drop.yaml", kDrop);
  const auto out = d.path() / "out";
  struct Case {
    const char* setting;
    const char* expect;
  };
  for (const Case& c : {Case{"integrator.stepp=0.01", "unknown field 'integrator.stepp'"},
                        Case{"integrator.step=-1", "integrator.step"},
                        Case{"duration", "expected FIELD=VALUE"},
                        Case{"vehicle.x=1", "is a value, not a mapping"},
                        Case{"metrics.3.name=x", "expected an index in 0..0"}}) {
    const CliResult r = run_fdyn("run '" + sc.string() + "' --out '" + out.string() + "' -q --set '" + c.setting + "'");
    EXPECT_EQ(r.exit_code, 2) << c.setting << ": " << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.setting << ": " << r.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.setting;
  }
}

// The same settings for every file of a batch: two files (the same closed-form drop from 100 m and
// from 50 m), both run for 3 s instead of 2.
TEST(RunSettings, BatchAppliesThemToEveryFile) {
  TempDir d;
  d.write("ball.yaml", kBall);
  const auto a = d.write("a.yaml", kDrop);
  std::string drop50 = kDrop;
  drop50.replace(drop50.find("[0, 100, 0]"), 11, "[0, 50, 0]");
  const auto b = d.write("b.yaml", drop50);
  const CliResult r = run_fdyn("batch '" + a.string() + "' '" + b.string() + "' -q --set duration=3 --out '" +
                               (d.path() / "o").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const auto& [stem, h0] : {std::pair<std::string, double>{"a", 100.0}, {"b", 50.0}}) {
    std::ifstream in(d.path() / "o" / stem / "summary.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_NEAR(j["metrics"]["h"]["value"].get<double>(), h0 - 0.5 * 9.80665 * 9.0, 1e-6) << stem;
    EXPECT_EQ(j["settings"][0].get<std::string>(), "duration=3") << stem;
  }
}
