//! Bad input for the trim condition block (scenario `initial: {trim:}`, `fdyn trim` options) and
//! the trim / trim-map / linearize commands.
#include <gtest/gtest.h>

#include "fdyn/io/errors.hpp"
#include "fdyn/sim/scenario.hpp"
#include "fdyn/models/tiltrotor/tiltrotor_trim.hpp"
#include "../support/test_util.hpp"
#include "fdyn/models/registry.hpp"

namespace fdyn {
namespace {

void expect_bad(const std::string& yaml, const std::string& fragment) {
  const ConfigNode n = ConfigNode::parse_string(yaml, "test");
  try {
    (void)read_trim_spec(n, 0.0);
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(TrimBadInput, ConditionBlockIsValidated) {
  expect_bad("{speed: 50, nacel: 0}", "nacelle");                 // unknown key, did-you-mean
  expect_bad("{speed: -5}", "speed");
  expect_bad("{speed: 5, climb_rate: 10}", "climb_rate");
  expect_bad("{bank: 20}", "bank");                               // a turn needs speed
  expect_bad("{speed: 60, bank: 20, sideslip: 3}", "sideslip");
  expect_bad("{speed: 60, nacelle: 120}", "nacelle");
  expect_bad("{speed: \"60 furlongs\"}", "speed");
  const TiltrotorTrimSpec s = read_trim_spec(ConfigNode::parse_string("{speed: 220 km/h, nacelle: 0, height: 100}", "t"), 0.0);
  EXPECT_NEAR(s.airspeed, 220 / 3.6, 1e-12);
  EXPECT_NEAR(s.delta, 0.0, 1e-15);
  EXPECT_NEAR(s.height, 100.0, 1e-15);
}

TEST(TrimBadInput, ScenarioTrimRejectsMotionFieldsAndOtherVehicles) {
  test::TempDir d;
  const std::string veh = test::source_path("data/vehicles/sphere.yaml").string();
  auto f = d.write("a.yaml", "vehicle: " + veh + "\nduration: 1\ninitial: {airspeed: 10, trim: {speed: 10}}\n");
  EXPECT_THROW(load_scenario(f), InputError);
  f = d.write("b.yaml", "vehicle: " + veh + "\nduration: 1\ninitial: {trim: {speed: 10}}\n");
  try {
    load_scenario(f);
    ADD_FAILURE() << "trim accepted for a sphere";
  } catch (const InputError& e) {  // a drag-only sphere has no steady flight: a limit binds
    EXPECT_NE(std::string(e.what()).find("no trim within the limits"), std::string::npos) << e.what();
  }
}

TEST(TrimBadInput, CommandsRejectBadArguments) {
  const std::string tr = test::source_path("data/vehicles/tiltrotor_paper000.yaml").string();
  const std::string sphere = test::source_path("data/vehicles/sphere.yaml").string();
  auto r = test::run_fdyn("trim " + sphere);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = test::run_fdyn("trim " + tr + " --speed '60 parsecs'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = test::run_fdyn("trim " + tr + " --bank 30");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = test::run_fdyn("trim " + tr + " --load-form blades");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = test::run_fdyn("trim-map " + tr + " --speeds 0 100");
  EXPECT_NE(r.exit_code, 0) << r.output;
  r = test::run_fdyn("trim-map " + tr + " --speeds 0 100 -5");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = test::run_fdyn("linearize " + tr + " --outputs no_such_output");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = test::run_fdyn("linearize " + sphere);
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

// Power limit binding through the CLI: exit code 3 and the limit named.
TEST(TrimBadInput, NoTrimWithinLimitsExitsWith3) {
  const std::string tr = test::source_path("data/vehicles/tiltrotor_paper000.yaml").string();
  const auto r = test::run_fdyn("trim " + tr + " --load-form revolution_average -V 80 -d 0 --climb-rate 30 -q");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("power required"), std::string::npos) << r.output;
}

// `fdyn trim`/`linearize --environment FILE` work over a flat Earth: a round Earth in that file is
// not silently dropped, the command says so (and still trims, exit 0); a flat one gives no note.
TEST(TrimBadInput, RoundEarthEnvironmentOnTheCommandLineIsNamed) {
  test::TempDir d;
  const std::string v = test::source_path("data/vehicles/f16_tabulated.yaml").string();
  const auto round = d.write("round.yaml", "environment: {atmosphere: isa, earth: wgs84}\n");
  const auto flat = d.write("flat.yaml", "environment: {atmosphere: isa, earth: flat}\n");
  auto r = test::run_fdyn("trim " + v + " -V 150 -H 3000 -q --environment '" + round.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("round.yaml: environment.earth"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("flat Earth"), std::string::npos) << r.output;
  r = test::run_fdyn("linearize " + v + " -V 150 -H 3000 -q --environment '" + flat.string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("environment.earth"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace fdyn
