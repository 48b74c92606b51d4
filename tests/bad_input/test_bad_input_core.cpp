// Bad input through the command line: one case per class. Each must exit with code 2, print one
// clear message naming the file and the field (and line where known), and create no output.
#include <gtest/gtest.h>

#include "../support/test_util.hpp"

using namespace fdyn::test;

namespace {
const char* kBall =
    "type: rigid_body\n"
    "mass_properties:\n  mass: 5\n  inertia: {Ixx: 0.02, Iyy: 0.02, Izz: 0.02}\n"
    "reference: {area: 0.03, span: 0.2, chord: 0.2}\n"
    "aerodynamics: {axes: wind, c_xa: 0.47}\n";
const char* kScenario =
    "vehicle: ball.yaml\nduration: 1\noutput_rate: 10\nintegrator: {method: rk4, step: 0.01}\n"
    "initial: {position_g: [0, 100, 0]}\n";

struct Case {
  const char* name;
  std::string vehicle;                 // contents of ball.yaml
  std::string scenario;                // contents of s.yaml ("" = file missing)
  std::vector<std::string> expect;     // substrings of the message
};

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  if (p == std::string::npos) throw std::logic_error("test setup: '" + from + "' not found");
  return s.replace(p, from.size(), to);
}

void check_case(const Case& c) {
  TempDir d;
  d.write("ball.yaml", c.vehicle);
  if (!c.scenario.empty()) d.write("s.yaml", c.scenario);
  const auto out = d.path() / "out";
  const CliResult r = run_fdyn("run '" + (d.path() / "s.yaml").string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.output;
  for (const auto& e : c.expect) EXPECT_NE(r.output.find(e), std::string::npos) << c.name << ": expected '" << e << "' in:\n" << r.output;
  EXPECT_FALSE(std::filesystem::exists(out)) << c.name << ": output folder created";
  // One message, one line of "error:" (plus an optional context line).
  EXPECT_EQ(r.output.find("error:"), r.output.rfind("error:")) << c.name << ": " << r.output;
}
}  // namespace

TEST(BadInput, MissingFile) { check_case({"missing", kBall, "", {"s.yaml", "file not found"}}); }
TEST(BadInput, EmptyFile) { check_case({"empty", kBall, "\n  \n", {"s.yaml", "empty"}}); }
TEST(BadInput, NotYaml) { check_case({"not yaml", kBall, "vehicle: [ball.yaml\nduration: {", {"s.yaml:", "not valid YAML/JSON"}}); }
TEST(BadInput, TopLevelNotMapping) { check_case({"list", kBall, "- 1\n- 2\n", {"s.yaml", "top level must be a mapping"}}); }
TEST(BadInput, UnknownFieldWithHint) {
  check_case({"unknown", kBall, replace(kScenario, "duration:", "durration:"),
              {"s.yaml:2", "unknown field 'durration'", "did you mean 'duration'"}});
}
TEST(BadInput, MissingRequiredField) {
  check_case({"missing field", replace(kBall, "  mass: 5\n", ""), kScenario, {"ball.yaml", "missing required field 'mass_properties.mass'"}});
}
TEST(BadInput, WrongType) {
  check_case({"wrong type", kBall, replace(kScenario, "duration: 1", "duration: [1, 2]"), {"s.yaml:2", "'duration'", "expected a number"}});
}
TEST(BadInput, UnknownUnit) {
  check_case({"unit", kBall, replace(kScenario, "duration: 1", "duration: 1 fortnight"), {"s.yaml:2", "unknown unit 'fortnight'", "s, ms, min, h"}});
}
TEST(BadInput, NonFiniteNumber) {
  check_case({"nan", replace(kBall, "mass: 5", "mass: .nan"), kScenario, {"ball.yaml:3", "mass_properties.mass", "finite"}});
}
TEST(BadInput, NegativeMass) {
  check_case({"negative mass", replace(kBall, "mass: 5", "mass: -5"), kScenario, {"ball.yaml:3", "mass_properties.mass", "positive"}});
}
TEST(BadInput, InertiaNotPositiveDefinite) {
  check_case({"inertia", replace(kBall, "Ixx: 0.02, Iyy: 0.02, Izz: 0.02", "Ixx: 0.02, Iyy: 0.02, Izz: 0.02, Ixy: 0.05"), kScenario,
              {"ball.yaml", "mass_properties.inertia", "positive-definite"}});
}
TEST(BadInput, OutOfRange) {
  check_case({"range", kBall, replace(kScenario, "step: 0.01", "step: 5"), {"s.yaml:4", "integrator.step", "from 1e-07 to 1"}});
}
TEST(BadInput, TableNotIncreasing) {
  check_case({"table", replace(kBall, "c_xa: 0.47", "c_xa: {vs_alpha: {x: [0, 10, 5], y: [1, 2, 3]}}"), kScenario,
              {"ball.yaml", "aerodynamics.c_xa.vs_alpha", "strictly increasing"}});
}
TEST(BadInput, ReferencedFileMissing) {
  check_case({"ref", kBall, replace(kScenario, "vehicle: ball.yaml", "vehicle: nowhere.yaml"), {"s.yaml:1", "'vehicle'", "nowhere.yaml", "does not exist"}});
}
TEST(BadInput, UnknownVehicleType) {
  check_case({"type", replace(kBall, "type: rigid_body", "type: rigid_bdy"), kScenario, {"ball.yaml:1", "unknown vehicle type 'rigid_bdy'", "did you mean 'rigid_body'"}});
}
TEST(BadInput, UnknownChoice) {
  check_case({"choice", kBall, replace(kScenario, "method: rk4", "method: euler"), {"s.yaml:4", "integrator.method", "one of [rk4, rk5, dopri5]"}});
}
TEST(BadInput, VeryLargeFile) {
  TempDir d;
  d.write("ball.yaml", kBall);
  {
    std::ofstream big(d.path() / "s.yaml");
    big << kScenario << "# ";
    const std::string chunk(1 << 20, 'x');
    for (int i = 0; i < 65; ++i) big << chunk;
    big << "\n";
  }
  const auto out = d.path() / "out";
  const CliResult r = run_fdyn("run '" + (d.path() / "s.yaml").string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("larger than the limit"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// A run that diverges stops with exit code 3, says when and why, and leaves no result files.
TEST(BadInput, DivergenceIsReportedWithoutOutput) {
  TempDir d;
  // An unstable "vehicle": huge positive pitch-damping derivative makes the pitch rate explode.
  d.write("ball.yaml", replace(kBall, "c_xa: 0.47", "c_xa: 0.47, m_z: {derivatives: {omega_z_bar: 500}}"));
  d.write("s.yaml", replace(kScenario, "initial: {position_g: [0, 100, 0]}", "initial: {position_g: [0, 1000, 0], velocity_b: [50, 0, 0], rates_b: [0, 0, 1]}"));
  const auto out = d.path() / "out";
  const CliResult r = run_fdyn("run '" + (d.path() / "s.yaml").string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("t = "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("sanity limit"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out / "history.csv"));
}

TEST(Cli, VersionAndHelp) {
  EXPECT_EQ(run_fdyn("--version").exit_code, 0);
  const CliResult h = run_fdyn("--help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.output.find("run"), std::string::npos);
  const CliResult rh = run_fdyn("run --help");
  EXPECT_EQ(rh.exit_code, 0);
  EXPECT_NE(rh.output.find("Examples"), std::string::npos);
  EXPECT_NE(run_fdyn("frobnicate").exit_code, 0);
}

// Paths inside a scenario are relative to the scenario file: it runs from any directory.
TEST(Cli, RunsFromAnyDirectory) {
  TempDir d;
  d.write("sub/ball.yaml", kBall);
  d.write("sub/s.yaml", kScenario);
  const auto out = d.path() / "o";
  const CliResult r = run_fdyn("run sub/s.yaml --out '" + out.string() + "' --quiet", d.path());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out / "history.csv"));
  EXPECT_TRUE(std::filesystem::exists(out / "summary.json"));
  EXPECT_FALSE(std::filesystem::exists(out / "history.csv.part"));
}
