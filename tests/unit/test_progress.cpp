// The progress bar's text (apps/fdyn/progress.cpp is compiled into the test binary here: it
// lives in the command line, not in the library).
#include <gtest/gtest.h>

#include "../../apps/fdyn/progress.cpp"  // NOLINT(bugprone-suspicious-include)

namespace fdyn::cli {
namespace {

TEST(Progress, FormatShowsTimeRateAndEta) {
  // 30 of 90 simulated seconds in 3 real seconds: 10x real time, 6 s to go.
  const std::string s = Progress::format(30.0, 0.0, 90.0, 3.0, 100);
  EXPECT_NE(s.find(" 33%"), std::string::npos) << s;
  EXPECT_NE(s.find("t = 30.0/90.0 s"), std::string::npos) << s;
  EXPECT_NE(s.find("10× real time"), std::string::npos) << s;
  EXPECT_NE(s.find("ETA 6s"), std::string::npos) << s;
  EXPECT_EQ(s.front(), '[');
}

TEST(Progress, StudyFormatShowsRunsRateAndEta) {
  // 50 of 200 runs in 25 real seconds: 2 runs/s, 75 s to go.
  const std::string s = Progress::format_runs(50.0, 200.0, 25.0, 100);
  EXPECT_NE(s.find(" 25%"), std::string::npos) << s;
  EXPECT_NE(s.find("50/200 runs"), std::string::npos) << s;
  EXPECT_NE(s.find("2 runs/s"), std::string::npos) << s;
  EXPECT_NE(s.find("ETA 1m15s"), std::string::npos) << s;
  EXPECT_EQ(s.front(), '[');
}

TEST(Progress, NarrowTerminalDropsTheBar) {
  const std::string s = Progress::format(45.0, 0.0, 90.0, 1.0, 40);
  EXPECT_NE(s.front(), '[');
  EXPECT_NE(s.find("50%"), std::string::npos);
}

TEST(Progress, LongEtaInMinutesAndDone) {
  EXPECT_NE(Progress::format(10.0, 0.0, 1000.0, 10.0, 120).find("ETA 16m30s"), std::string::npos);
  EXPECT_NE(Progress::format(1000.0, 0.0, 1000.0, 10.0, 120).find("100%"), std::string::npos);
  EXPECT_NE(Progress::format(1000.0, 0.0, 1000.0, 10.0, 120).find("ETA 0s"), std::string::npos);
}

TEST(Progress, DisabledWhenNotATerminalOrQuiet) {
  // ctest runs with stderr redirected: the bar must stay off, and off with --quiet anyway.
  Progress quiet(false, 100.0);
  EXPECT_FALSE(quiet.enabled());
  if (!isatty(STDERR_FILENO)) {
    Progress p(true, 100.0);
    EXPECT_FALSE(p.enabled());
    p.update(50.0);
    p.finish();
    EXPECT_FALSE(p.shown());
  }
}

}  // namespace
}  // namespace fdyn::cli
