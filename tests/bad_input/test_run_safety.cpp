// Output safety and determinism of `fdyn run` / `fdyn batch`:
//  - an interrupted run (SIGINT) exits 130 and leaves no file under a final name;
//  - the same input gives bit-identical outputs, serial or in a parallel batch.
#include "fdyn/test_paths.hpp"
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "../support/test_util.hpp"

using namespace fdyn::test;

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST(RunSafety, InterruptLeavesNoFinalFiles) {
  TempDir d;
  d.write("ball.yaml",
          "type: rigid_body\nmass_properties: {mass: 5, inertia: {Ixx: 0.02, Iyy: 0.02, Izz: 0.02}}\n");
  // Far too long to finish: about 1e9 RK4 steps.
  const auto sc = d.write("long.yaml",
                          "vehicle: ball.yaml\nduration: 100000\noutput_rate: 1\nintegrator: {method: rk4, step: 1.0e-4}\n"
                          "environment: {gravity: none}\ninitial: {position_g: [0, 100, 0], velocity_b: [1, 0, 0]}\n");
  const auto out = d.path() / "out";
  const auto rc_file = d.path() / "rc";
  // FDYN_MAX_SAMPLES lifts the load-time cap on integration steps for this deliberately endless run.
  const std::string cmd = "( FDYN_MAX_SAMPLES=1e10 '" + std::string(FDYN_BINARY) + "' run '" + sc.string() + "' --out '" + out.string() +
                          "' --quiet 2> '" + (d.path() / "err").string() + "' & pid=$!; sleep 1; kill -INT $pid; wait $pid; echo $? > '" +
                          rc_file.string() + "' )";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(std::stoi(slurp(rc_file)), 130);
  EXPECT_NE(slurp(d.path() / "err").find("interrupted at t ="), std::string::npos) << slurp(d.path() / "err");
  EXPECT_FALSE(std::filesystem::exists(out / "history.csv"));
  EXPECT_FALSE(std::filesystem::exists(out / "summary.json"));
  if (std::filesystem::exists(out))
    for (const auto& e : std::filesystem::recursive_directory_iterator(out)) ADD_FAILURE() << "left behind: " << e.path();
}

TEST(RunSafety, SerialAndBatchOutputsAreBitIdentical) {
  TempDir d;
  const auto sphere = source_path("data/scenarios/sphere_drop.yaml").string();
  const auto study = source_path("data/studies/high_alpha.yaml").string();
  ASSERT_EQ(run_fdyn("run '" + sphere + "' --out '" + (d.path() / "serial/sphere_drop").string() + "' -q").exit_code, 0);
  ASSERT_EQ(run_fdyn("run '" + study + "' --out '" + (d.path() / "serial/high_alpha").string() + "' -q").exit_code, 0);
  const CliResult b = run_fdyn("batch '" + sphere + "' '" + study + "' -j 2 -q --out '" + (d.path() / "batch").string() + "'");
  ASSERT_EQ(b.exit_code, 0) << b.output;
  for (const char* f : {"sphere_drop/history.csv", "high_alpha/fig07_alpha0.csv", "high_alpha/fig16_indicators_alpha0.csv",
                        "high_alpha/fig06_cobra.csv", "high_alpha/linear_C.json"}) {
    const std::string a = slurp(d.path() / "serial" / f), c = slurp(d.path() / "batch" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_TRUE(a == c) << f << " differs between serial and batch";
  }
}

TEST(RunSafety, BatchRejectsCollidingOutputNames) {
  TempDir d;
  const auto a = d.write("a/s.yaml", "x: 1\n"), b = d.write("b/s.yaml", "x: 1\n");
  const CliResult r = run_fdyn("batch '" + a.string() + "' '" + b.string() + "' --out '" + (d.path() / "o").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("same name"), std::string::npos) << r.output;
}
