// Hardening: output integrity, no crash or runaway on any command-line value,
// signals honoured by every long command, and input checks/messages (docs/testing.md lists each
// class with its test here).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "../support/test_util.hpp"
#include "fdyn/io/config.hpp"
#include "fdyn/output/output.hpp"
#include "fdyn/io/table_reader.hpp"
#include "fdyn/math/table.hpp"
#include "fdyn/models/registry.hpp"
#include "fdyn/rotor/rotor.hpp"
#include "fdyn/sim/scenario.hpp"
#include "fdyn/vehicle/vehicle.hpp"

using namespace fdyn;
using namespace fdyn::test;
namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

const std::string kBall = "type: rigid_body\nmass_properties: {mass: 5, inertia: {Ixx: 0.02, Iyy: 0.02, Izz: 0.02}}\n";
std::string scenario(const std::string& extra = "", const std::string& vehicle = "ball.yaml") {
  return "vehicle: " + vehicle + "\nduration: 1\noutput_rate: 10\nintegrator: {method: rk4, step: 0.01}\n" +
         "initial: {position_g: [0, 100, 0]}\n" + extra;
}
std::string rotor() { return "'" + source_path("data/rotors/paper000_rotor.yaml").string() + "'"; }
std::string q(const fs::path& p) { return "'" + p.string() + "'"; }
std::size_t entries(const fs::path& d) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(d)) (void)e, ++n;
  return n;
}
}  // namespace

// ---- output integrity ---------------------------------------------------------------------

TEST(OutputIntegrity, TemporaryNamesAreUniquePerProcess) {
  TempDir d;
  OutputDir out(d.path() / "o");
  out.write_text("a.txt", "x");
  std::string tmp;
  for (const auto& e : fs::directory_iterator(d.path() / "o"))
    if (e.path().extension() == ".part") tmp = e.path().filename().string();
  EXPECT_TRUE(has(tmp, "." + std::to_string(::getpid()) + "-")) << tmp;
}

TEST(OutputIntegrity, FolderInUseIsRefusedStaleLockTakenOver) {
  TempDir d;
  const auto sc = d.write("s.yaml", scenario());
  d.write("ball.yaml", kBall);
  const auto out = d.path() / "o";
  fs::create_directories(out);
  std::ofstream(out / kOutputMarker) << "x\n";
  std::ofstream(out / kOutputLock) << ::getpid() << "\n";  // a live process holds it
  auto r = run_fdyn("run " + q(sc) + " --out " + q(out) + " -q");
  EXPECT_EQ(r.exit_code, 4) << r.output;
  EXPECT_TRUE(has(r.output, "in use")) << r.output;
  EXPECT_FALSE(fs::exists(out / "history.csv"));
  std::ofstream(out / kOutputLock) << "999999999\n";  // no such process: stale
  r = run_fdyn("run " + q(sc) + " --out " + q(out) + " -q");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "history.csv"));
  EXPECT_FALSE(fs::exists(out / kOutputLock)) << "lock not released";
}

TEST(OutputIntegrity, CommitIsAllOrNothing) {
  TempDir d;
  const auto dir = d.path() / "o";
  {
    OutputDir out(dir);
    out.write_text("a.txt", "old");
    out.commit();
  }
  fs::create_directories(dir / "b.txt");  // a folder where a file must go
  EXPECT_THROW(OutputDir(dir).write_text("b.txt", "x"), std::runtime_error);  // refused at write time
  fs::remove(dir / "b.txt");
  OutputDir out(dir);
  out.write_text("a.txt", "new");
  out.write_text("b.txt", "new");
  fs::create_directories(dir / "b.txt");  // the target turns into a folder before the commit
  EXPECT_THROW(out.commit(), std::runtime_error);
  out.discard();
  EXPECT_EQ(slurp(dir / "a.txt"), "old");
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".part") << e.path();
}

TEST(OutputIntegrity, JsonToFolderAndFifo) {
  TempDir d;
  fs::create_directories(d.path() / "j");
  auto r = run_fdyn("rotor " + rotor() + " --collective 5 --json " + q(d.path() / "j"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r.output, "is a folder")) << r.output;
  EXPECT_EQ(entries(d.path()), 1u) << "a temporary was left behind";
  const auto fifo = d.path() / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string cmd = "cat " + q(fifo) + " > " + q(d.path() / "copy") + " & '" + std::string(FDYN_BINARY) +
                          "' rotor " + rotor() + " --collective 5 --json " + q(fifo) + " > /dev/null; rc=$?; wait; exit $rc";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_TRUE(fs::is_fifo(fifo)) << "the FIFO was replaced by a regular file";
  EXPECT_TRUE(has(slurp(d.path() / "copy"), "\"points\""));
}

TEST(OutputIntegrity, OutputsThatOverwriteInputsAreRefused) {
  TempDir d;
  const auto out = d.path() / "o";
  fs::create_directories(out);
  std::ofstream(out / kOutputMarker) << "x\n";
  d.write("o/report.html", kBall);  // the vehicle file is named like an output
  const auto sc = d.write("s.yaml", scenario("", "o/report.html"));
  auto r = run_fdyn("run " + q(sc) + " --out " + q(out) + " -q");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r.output, "would overwrite the input")) << r.output;
  EXPECT_EQ(slurp(out / "report.html"), kBall);
  r = run_fdyn("rotor " + rotor() + " --collective 5 --json " + rotor());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r.output, "is an input file")) << r.output;
}

TEST(OutputIntegrity, ForeignNonEmptyFolderNeedsForce) {
  TempDir d;
  const auto sc = d.write("s.yaml", scenario());
  d.write("ball.yaml", kBall);
  d.write("mine/thesis.tex", "precious");
  auto r = run_fdyn("run " + q(sc) + " --out " + q(d.path() / "mine") + " -q");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r.output, "--force")) << r.output;
  EXPECT_FALSE(fs::exists(d.path() / "mine/history.csv"));
  r = run_fdyn("run " + q(sc) + " --out " + q(d.path() / "mine") + " -q --force");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(d.path() / "mine" / kOutputMarker));
  r = run_fdyn("run " + q(sc) + " --out " + q(d.path() / "mine") + " -q");  // now marked as fdyn's
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(OutputIntegrity, DiscardedResultLeavesNoEmptyFolder) {
  TempDir d;
  {
    OutputDir out(d.path() / "a/b/c");
    out.write_text("figures/x.txt", "x");
  }  // not committed
  EXPECT_FALSE(fs::exists(d.path() / "a")) << "empty folders left behind";
}

// A sweep point without a steady solution is a failed result: exit 3, the point named on stdout and
// no JSON file. Two ways to fail: the revolution-average iteration does not converge (a windmilling
// disk at 80 deg with -40 deg collective), and the individual-blade march diverges (80 deg collective,
// mu = 1, disk edgewise), which must end at once with a message instead of looping on a huge angle.
TEST(OutputIntegrity, RotorSweepWithoutSteadySolutionWritesNoJson) {
  TempDir d;
  const auto j = d.path() / "sweep.json";
  auto r = run_fdyn("rotor " + rotor() + " --load-form revolution_average --collective -40 --mu 0.9 --shaft-angle 80 --json " + q(j));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(has(r.output, "did not converge")) << r.output;
  EXPECT_TRUE(has(r.output, "not written")) << r.output;
  EXPECT_FALSE(fs::exists(j));
  r = run_fdyn("rotor " + rotor() + " --collective 80 --mu 1 --shaft-angle -89 --json " + q(j));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(has(r.output, "no steady solution")) << r.output;
  EXPECT_FALSE(fs::exists(j));
  EXPECT_EQ(entries(d.path()), 0u) << "a temporary was left behind";
}

TEST(OutputIntegrity, FailedPlotLeavesNoFiguresFolder) {
  TempDir d;
  d.write("run/history.csv", "t (s),x (m)\n0,1\n");
  const auto r = run_fdyn("plot " + q(d.path() / "run") + " --python /bin/false");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(d.path() / "run/figures"));
}

// ---- no crash, no runaway -------------------------------------------------------------------

TEST(CliNumbers, NonFiniteAndOutOfRangeOptionsAreRefusedBeforeAnyOutput) {
  for (const std::string opt : {"--collective nan", "--collective 1e308", "--mu nan", "--shaft-angle nan",
                                "--rpm 0", "--rpm nan", "--density inf", "--collective 0 10 0", "--collective 0x1p3"}) {
    const auto r = run_fdyn("rotor " + rotor() + " " + opt);
    EXPECT_EQ(r.exit_code, 2) << opt << ": " << r.output;
    EXPECT_TRUE(has(r.output, opt.substr(0, opt.find(' ')))) << opt << ": " << r.output;
    EXPECT_FALSE(has(r.output, "# rotor")) << opt << ": table header printed before the check";
  }
  const auto ok = parse_option_range("--x", {"0", "1", "0.25"}, Dim::none, 0, 1);
  EXPECT_EQ(ok.size(), 5u);
  EXPECT_THROW(parse_option_number("--x", std::string("1\0", 2)), InputError);
}

TEST(CliNumbers, TrimOptions) {
  const auto v = "'" + source_path("data/vehicles/tiltrotor_paper000.yaml").string() + "'";
  auto r = run_fdyn("trim " + v + " --heading 1e300 -q");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r.output, "heading")) << r.output;
  r = run_fdyn("trim-map " + v + " --speeds nan -q");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  TempDir d;
  r = run_fdyn("linearize " + v + " --json " + q(d.path() / "a") + " --matlab " + q(d.path() / "a"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r.output, "same file")) << r.output;
}

TEST(CliNumbers, ReportOriginOptions) {
  // The geographic origin of `fdyn report --exports`: non-finite or out-of-range values are
  // refused (exit 2, option named) before anything is read or written.
  TempDir d;
  for (const std::string opt : {"--lat nan", "--lat 95", "--lon inf", "--lon -181", "--alt nan", "--alt 1e9"}) {
    const auto r = run_fdyn("report " + q(d.path()) + " --exports " + opt);
    EXPECT_EQ(r.exit_code, 2) << opt << ": " << r.output;
    EXPECT_TRUE(has(r.output, opt.substr(0, opt.find(' ')))) << opt << ": " << r.output;
  }
  EXPECT_FALSE(fs::exists(d.path() / "report.html"));
}

TEST(Signals, RotorSweepHonoursSigint) {
  TempDir d;
  const std::string cmd = "( '" + std::string(FDYN_BINARY) + "' rotor " + rotor() +
                          " --collective 0 9 0.001 --json " + q(d.path() / "r.json") + " > /dev/null 2> " +
                          q(d.path() / "err") + " & pid=$!; sleep 1; kill -INT $pid; wait $pid; echo $? > " +
                          q(d.path() / "rc") + " )";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(std::stoi(slurp(d.path() / "rc")), 130);
  EXPECT_TRUE(has(slurp(d.path() / "err"), "interrupted")) << slurp(d.path() / "err");  // not killed: it stopped
  EXPECT_FALSE(fs::exists(d.path() / "r.json"));
}

TEST(Signals, InterruptedStudyLeavesNoFolder) {
  TempDir d;
  const auto out = d.path() / "study";
  // SIGINT is sent every 20 ms until the study stops: a background process of a non-interactive
  // shell ignores SIGINT until fdyn installs its handler (later under the sanitizers), so one early
  // signal could be lost. The study takes about 0.2 s in Release, seconds under the sanitizers.
  const std::string cmd = "( '" + std::string(FDYN_BINARY) + "' run '" + source_path("data/studies/high_alpha.yaml").string() +
                          "' --out " + q(out) + " -q 2> " + q(d.path() / "err") +
                          " & pid=$!; n=0; while [ $n -lt 1500 ] && [ -e /proc/$pid ] && ! grep -qs ' Z ' /proc/$pid/stat;"
                          " do kill -INT $pid 2>/dev/null; sleep 0.02; n=$((n+1)); done;"
                          " wait $pid; echo $? > " + q(d.path() / "rc") + " )";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const int rc = std::stoi(slurp(d.path() / "rc"));
  EXPECT_EQ(rc, 130) << slurp(d.path() / "err");
  EXPECT_FALSE(fs::exists(out)) << "an empty output folder was left behind";
}

TEST(SizeCaps, RowsSamplesAndControllerRateAreCheckedAtLoad) {
  TempDir d;
  d.write("ball.yaml", kBall);
  const auto big = d.write("big.yaml", "vehicle: ball.yaml\nduration: 1e7\noutput_rate: 100000\n"
                                       "initial: {position_g: [0, 100, 0]}\n");
  auto r = run_fdyn("run " + q(big) + " --out " + q(d.path() / "o") + " -q");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r.output, "FDYN_MAX_ROWS")) << r.output;
  EXPECT_TRUE(has(r.output, "big.yaml:2")) << r.output;
  // A controller at 1 GHz: 1e9 samples per simulated second.
  fs::copy(source_path("data"), d.path() / "data", fs::copy_options::recursive);
  const auto ctl = d.path() / "data/controllers/tiltrotor_autopilot.yaml";
  std::string c = slurp(ctl);
  c.replace(c.find("rate: 100 Hz"), 12, "rate: 1e9 Hz");
  std::ofstream(ctl) << c;
  try {
    (void)load_scenario(ConfigNode::load_file(d.path() / "data/scenarios/tiltrotor_case1_conversion_extended.yaml"));
    FAIL() << "accepted";
  } catch (const InputError& e) {
    // Refused at load, either by the controller file's own rate range or by the sample cap.
    EXPECT_TRUE(has(e.what(), "FDYN_MAX_SAMPLES") || has(e.what(), "field 'rate'")) << e.what();
    EXPECT_TRUE(has(e.what(), "tiltrotor_autopilot.yaml")) << e.what();
  }
  // The high-alpha study: output_step and the balance-curve step.
  const std::string study = slurp(source_path("data/studies/high_alpha.yaml"));
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"output_step: 0.05 s", "output_step: 1e-9 s"}, {"step: 0.25 deg}", "step: 1e-9 deg}"}}) {
    std::string s = study;
    s.replace(s.find(from), from.size(), to);
    s = std::regex_replace(s, std::regex("vehicle: *([^\\n#]+)"), "vehicle: " + source_path("data/studies").string() + "/$1");
    const auto f = d.write("st.yaml", s);
    r = run_fdyn("run " + q(f) + " --out " + q(d.path() / "so") + " -q");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_TRUE(has(r.output, "FDYN_MAX_ROWS")) << r.output;
  }
  EXPECT_FALSE(fs::exists(d.path() / "o"));
  // perturbed_alpha0 far outside +-90 deg was wrapped silently.
  std::string s = std::regex_replace(study, std::regex("perturbed_alpha0: *[^\n#]+"), "perturbed_alpha0: 1e6 deg");
  s = std::regex_replace(s, std::regex("vehicle: *([^\n#]+)"), "vehicle: " + source_path("data/studies").string() + "/$1");
  r = run_fdyn("run " + q(d.write("pa.yaml", s)) + " --out " + q(d.path() / "so") + " -q");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r.output, "perturbed_alpha0")) << r.output;
}

// ---- input checking -------------------------------------------------------------------------

TEST(InputChecks, DuplicateKeysNameBothLines) {
  try {
    ConfigNode::parse_string("a: 1\nb:\n  c: 2\n  c: 3\n", "f.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e.what(), "f.yaml:4")) << e.what();
    EXPECT_TRUE(has(e.what(), "line 3")) << e.what();
  }
  EXPECT_THROW(ConfigNode::parse_string("{\"a\": 1, \"a\": 2}", "f.json"), InputError);
  EXPECT_THROW(ConfigNode::parse_string("a: 1\n---\na: 2\n", "f.yaml"), InputError);  // a second document
}

TEST(InputChecks, TiltrotorInertiaMustBePositiveDefinite) {
  TempDir d;
  fs::copy(source_path("data"), d.path() / "data", fs::copy_options::recursive);
  const auto f = d.path() / "data/vehicles/tiltrotor_paper000.yaml";
  std::string s = slurp(f);
  s.replace(s.find("Ixy: 220"), 8, "Ixy: 1e6");
  std::ofstream(f) << s;
  try {
    (void)load_vehicle(f);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e.what(), "positive-definite")) << e.what();
    EXPECT_TRUE(has(e.what(), "inertia_airplane")) << e.what();
  }
}

TEST(InputChecks, UsageErrorsExitOne) {
  for (const std::string args : {"run", "rotor a b c", "batch --jobs 0 x", "run --out '' x.yaml"}) {
    const auto r = run_fdyn(args);
    EXPECT_EQ(r.exit_code, 1) << args << ": " << r.output;
  }
  const auto r = run_fdyn("frobnicate");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r.output, "unknown sub-command 'frobnicate'")) << r.output;
  EXPECT_EQ(run_fdyn("tirm x").output.find("did you mean 'trim'") != std::string::npos, true);
}

TEST(InputChecks, NonsenseIsRefused) {
  TempDir d;
  d.write("ball.yaml", kBall);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"metrics:\n  - {name: m, of: V, stat: max, from: 5, to: 1}\n", "metrics[0].to"},
      {"metrics:\n  - {name: m, of: V, stat: max, from: 50}\n", "metrics[0].from"},
  };
  for (const auto& [extra, field] : cases) {
    const auto f = d.write("s.yaml", scenario(extra));
    const auto r = run_fdyn("run " + q(f) + " --out " + q(d.path() / "o") + " -q");
    EXPECT_EQ(r.exit_code, 2) << extra << r.output;
    EXPECT_TRUE(has(r.output, field)) << r.output;
  }
  const auto rk = d.write("rk.yaml", "vehicle: ball.yaml\nduration: 1\nintegrator: {method: rk4, step: 0.01, rtol: 1e-6}\n");
  auto r = run_fdyn("run " + q(rk) + " --out " + q(d.path() / "o") + " -q");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r.output, "rtol")) << r.output;
  // A CSV table row with more cells than the header.
  d.write("t.csv", "x,y\n0,1\n1,2,3\n");
  const auto n = ConfigNode::parse_string("t: {csv: " + (d.path() / "t.csv").string() + "}\n", "v.yaml");
  EXPECT_THROW((void)read_table1d(n["t"], Dim::none, Dim::none), InputError);
}

TEST(InputChecks, MessagesNameTheRightPlace) {
  TempDir d;
  // UTF-8 BOM in a CSV table and in a history CSV is skipped.
  d.write("t.csv", "\xEF\xBB\xBF" "alpha (deg),cl\n0,0\n10,1\n");
  const auto n = ConfigNode::parse_string("t: {csv: " + (d.path() / "t.csv").string() + ", x_column: alpha (deg)}\n", "v.yaml");
  EXPECT_NO_THROW((void)read_table1d(n["t"], Dim::angle, Dim::none));
  d.write("h.csv", "\xEF\xBB\xBF" "t (s),x (m)\n0,1e-310\n");
  const History h = read_history_csv(d.path() / "h.csv");
  EXPECT_EQ(h.columns[0].name, "t");
  // Breakpoints: at the CSV row, in the file's unit (degrees), naming the referencing file.
  d.write("b.csv", "alpha (deg),cl\n0,0\n10,1\n5,2\n");
  const auto nb = ConfigNode::parse_string("t: {csv: " + (d.path() / "b.csv").string() + "}\n", "v.yaml");
  try {
    (void)read_table1d(nb["t"], Dim::angle, Dim::none);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e.what(), "b.csv:4")) << e.what();
    EXPECT_TRUE(has(e.what(), "breakpoint 5 ")) << e.what();
    EXPECT_TRUE(has(e.what(), "v.yaml")) << e.what();
  }
  // Subnormal numbers are numbers.
  EXPECT_NEAR(ConfigNode::parse_string("a: 1e-310\n", "f")["a"].number(), 1e-310, 1e-320);
  // `duration: ~` at its own line.
  try {
    (void)ConfigNode::parse_string("a: 1\nduration: ~\n", "f.yaml")["duration"];
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e.what(), "f.yaml:2")) << e.what();
  }
  // NUL bytes printed escaped.
  try {
    (void)ConfigNode::parse_string(std::string("a: \"x\\0y\"\n"), "f.yaml")["a"].number();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\0'), std::string::npos);
    EXPECT_TRUE(has(e.what(), "\\x00")) << e.what();
  }
  // A symbolic link loop is not "file not found".
  fs::create_symlink(d.path() / "loop2", d.path() / "loop1");
  fs::create_symlink(d.path() / "loop1", d.path() / "loop2");
  try {
    (void)ConfigNode::load_file(d.path() / "loop1");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e.what(), "link loop")) << e.what();
  }
  // trim height outside the atmosphere: the trim field is named, not initial.position_g.
  const auto sc = d.write("tr.yaml", "vehicle: " + source_path("data/vehicles/tiltrotor_paper000.yaml").string() +
                                         "\nduration: 1\ninitial: {trim: {height: 1e6}}\n");
  const auto r = run_fdyn("run " + q(sc) + " --out " + q(d.path() / "o") + " -q");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(has(r.output, "trim.height")) << r.output;
  // An error inside a referenced airfoil file names the file that referenced it.
  fs::copy(source_path("data"), d.path() / "data", fs::copy_options::recursive);
  const auto af = d.path() / "data/airfoils/naca23012.yaml";
  std::ofstream(af, std::ios::app) << "\nbogus_field: 1\n";
  try {
    (void)RotorModel::load(d.path() / "data/rotors/paper000_rotor.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_TRUE(has(e.what(), "naca23012.yaml")) << e.what();
    EXPECT_TRUE(has(e.what(), "paper000_rotor.yaml")) << e.what();
  }
}

TEST(InputChecks, MalformedStreamsEndWithAnError) {
  // yaml-cpp's LoadAll never returns on these (found by fuzzing); the reader must end with an InputError.
  for (const std::string& text : {std::string(",]"), std::string(",\xd4"), std::string("\0\0\0,\xec\x06v2}ad \n[[[[[[", 17)})
    EXPECT_THROW(ConfigNode::parse_string(text, "stream"), InputError);
}

TEST(InputChecks, SecondDocumentAndTrailingTextAreToldApart) {
  auto message = [](const std::string& text) {
    try {
      ConfigNode::parse_string(text, "f.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string doc = message("a: 1\n---\nb: 2\n");
  EXPECT_TRUE(has(doc, "f.yaml:2: a second YAML document")) << doc;
  const std::string junk = message(",]");
  EXPECT_TRUE(has(junk, "not valid YAML/JSON")) << junk;
  EXPECT_FALSE(has(junk, "second YAML document")) << junk;
  // Texts where a first document ends before the text does, each found by the second parse (the
  // root indented, so that a line in column 0 starts another document; a document-end marker with
  // text after it; a flow root followed by another; CR line breaks), and a block mapping in
  // column 0 without markers, which is one document.
  EXPECT_TRUE(has(message("  a: 1\nb: 2\n"), "not valid YAML/JSON: unexpected text after the end of the document"))
      << message("  a: 1\nb: 2\n");
  EXPECT_TRUE(has(message("a: 1\n... x\n"), "f.yaml:2")) << message("a: 1\n... x\n");
  EXPECT_TRUE(has(message("{a: 1} {b: 2}"), "unexpected text after the end of the document")) << message("{a: 1} {b: 2}");
  EXPECT_TRUE(has(message("a: 1\r---\rb: 2\r"), "f.yaml")) << message("a: 1\r---\rb: 2\r");
  EXPECT_EQ(message("a: 1\nb: [1,\n2]\nc: {d: 3}\n# ---\n"), "no error");
}
