// Monte Carlo studies (sim/montecarlo.hpp, sim/counter_rng.hpp): the generator against its
// published known answers and its distributions against their moments; runs against the closed
// form of a drag-free throw; results independent of how runs are split over threads.
#include <gtest/gtest.h>

#include <cmath>

#include "fdyn/io/errors.hpp"
#include "fdyn/math/types.hpp"
#include "fdyn/sim/counter_rng.hpp"
#include "fdyn/models/registry.hpp"
#include "fdyn/sim/montecarlo.hpp"
#include "../support/test_util.hpp"

using namespace fdyn;
namespace mc = fdyn::montecarlo;

namespace {
std::filesystem::path fixture(const char* f) { return std::filesystem::path(FDYN_SOURCE_DIR) / "tests/fixtures/montecarlo" / f; }
}  // namespace

// Known answers of Philox4x32-10 from the kat_vectors file of the Random123 distribution (D. E.
// Shaw Research; the three "philox4x32 10" lines: counter, key -> output), the reference of
// Salmon et al., "Parallel random numbers: as easy as 1, 2, 3", SC'11.
TEST(MonteCarloRng, PhiloxKnownAnswers) {
  EXPECT_EQ(philox4x32_10({0, 0, 0, 0}, {0, 0}), (PhiloxCounter{0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}));
  EXPECT_EQ(philox4x32_10({0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff}, {0xffffffff, 0xffffffff}),
            (PhiloxCounter{0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}));
  EXPECT_EQ(philox4x32_10({0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344}, {0xa4093822, 0x299f31d0}),
            (PhiloxCounter{0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}));
}

// Moments of U(0,1) (mean 1/2, variance 1/12) and N(0,1) (0, 1) from 200000 draws: within 5
// standard errors; streams of different runs are uncorrelated (|r| < 5/sqrt(n)).
TEST(MonteCarloRng, UniformAndNormalMoments) {
  const int n = 200000;
  double su = 0, su2 = 0, sn = 0, sn2 = 0, sxy = 0;
  CounterRng a(1234, 0, 0), b(1234, 1, 0), c(1234, 2, 0);
  for (int i = 0; i < n; ++i) {
    const double u = a.uniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u, su2 += u * u;
    const double z = b.normal();
    sn += z, sn2 += z * z;
    sxy += (c.uniform() - 0.5) * (u - 0.5);
  }
  const double mu = su / n, vu = su2 / n - mu * mu, mz = sn / n, vz = sn2 / n - mz * mz;
  EXPECT_NEAR(mu, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(vu, 1.0 / 12, 5 * std::sqrt(1.0 / 180 / n));  // var of (u-1/2)^2 = 1/80 - 1/144 = 1/180
  EXPECT_NEAR(mz, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(vz, 1.0, 5 * std::sqrt(2.0 / n));
  EXPECT_LT(std::abs(sxy / n * 12), 5 / std::sqrt(n));
}

// The same (seed, run, variable) gives the same numbers wherever it is evaluated.
TEST(MonteCarloRng, StreamIsAFunctionOfItsCounter) {
  CounterRng a(99, 12345, 3), b(99, 12345, 3), other(99, 12346, 3);
  for (int i = 0; i < 5; ++i) {
    const auto x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    EXPECT_NE(x, other.next_u64());
  }
}

// Wilson score interval: 8 of 10 -> [0.4902, 0.9433] (Wilson 1927; Newcombe, Stat. Med. 1998,
// table I); 0 of 20 -> [0, 0.1611]. Percentiles by linear interpolation of order statistics.
TEST(MonteCarloStats, WilsonIntervalAndPercentiles) {
  auto [lo, hi] = mc::wilson_interval(8, 10);
  EXPECT_NEAR(lo, 0.4902, 1e-4);
  EXPECT_NEAR(hi, 0.9433, 1e-4);
  std::tie(lo, hi) = mc::wilson_interval(0, 20);
  EXPECT_NEAR(lo, 0.0, 1e-12);
  EXPECT_NEAR(hi, 0.1611, 1e-4);
  const std::vector<double> v = {1, 2, 3, 4, 5};
  EXPECT_DOUBLE_EQ(mc::percentile(v, 50), 3);
  EXPECT_DOUBLE_EQ(mc::percentile(v, 95), 4.8);
  EXPECT_DOUBLE_EQ(mc::percentile(v, 0), 1);
}

// Drawn values follow their distributions: a truncated normal stays in [min, max] with the
// analytic mean mu + sigma (phi(a) - phi(b)) / (Phi(b) - Phi(a)); uniform inside its bounds;
// the sequence cycles with the run index.
TEST(MonteCarloStudy, DrawsFollowTheirDistributions) {
  mc::Study s = mc::read_study(ConfigNode::load_file(fixture("drop.yaml")), model_registry());
  ASSERT_EQ(s.fields.size(), 4u);
  EXPECT_DOUBLE_EQ(s.fields[2].nominal, 5.0);
  EXPECT_EQ(s.fields[2].unit, "kg");
  EXPECT_DOUBLE_EQ(s.fields[2].sigma, 0.5);  // 10 % of 5 kg
  const int n = 20000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const auto d = mc::draw(s, i);
    ASSERT_GE(d[0], 990.0);
    ASSERT_LE(d[0], 1010.0);
    ASSERT_GE(d[2], 4.0);
    ASSERT_LE(d[2], 6.0);
    ASSERT_EQ(d[3], (std::vector<double>{2, 1.5, 1})[i % 3]);
    sum += d[2];
  }
  auto phi = [](double x) { return std::exp(-0.5 * x * x) / std::sqrt(2 * kPi); };
  auto Phi = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
  const double a = -2, b = 2;  // (4 - 5) / 0.5, (6 - 5) / 0.5
  const double mean = 5 + 0.5 * (phi(a) - phi(b)) / (Phi(b) - Phi(a));
  EXPECT_NEAR(sum / n, mean, 5 * 0.5 / std::sqrt(n));
}

// Each run flies its drawn values: final height = h0 + v0 T - g0 T^2 / 2 (drag-free body, RK4
// exact for a quadratic; to 1e-6 m), for the drawn h0, v0 and duration T.
TEST(MonteCarloStudy, RunsFlyTheirDrawnValues) {
  const mc::Study s = mc::read_study(ConfigNode::load_file(fixture("drop.yaml")), model_registry());
  const auto runs = mc::run_all(s, 1);
  ASSERT_EQ(runs.size(), 24u);
  for (const auto& r : runs) {
    ASSERT_FALSE(r.failed) << r.stop_reason;
    const double T = r.drawn[3], h = r.drawn[0] + r.drawn[1] * T - 0.5 * kStandardGravity * T * T;
    EXPECT_NEAR(r.metrics[0], h, 1e-6) << "run " << r.index;
    EXPECT_EQ(r.pass, h >= 1000) << "run " << r.index;
  }
  const auto j = mc::summary(s, runs);
  std::size_t k = 0;
  for (const auto& r : runs) k += r.pass ? 1 : 0;
  EXPECT_EQ(j["metrics"]["final_height"]["limit"]["pass"].get<std::size_t>(), k);
  EXPECT_EQ(j["all_limits"]["of"].get<std::size_t>(), 24u);
}

// A field of the controller file: the dispersed gain k of y = k * 1 is the run's logged output.
TEST(MonteCarloStudy, ControllerFieldReachesTheController) {
  const mc::Study s = mc::read_study(ConfigNode::load_file(fixture("controller_gain.yaml")), model_registry());
  ASSERT_EQ(s.fields.size(), 1u);
  EXPECT_EQ(s.fields[0].file.filename(), "gain.yaml");
  EXPECT_DOUBLE_EQ(s.fields[0].nominal, 2.0);
  const auto runs = mc::run_all(s, 2);
  for (const auto& r : runs) {
    ASSERT_FALSE(r.failed) << r.stop_reason;
    EXPECT_GE(r.drawn[0], 1.0);
    EXPECT_LE(r.drawn[0], 3.0);
    EXPECT_NEAR(r.metrics[0], r.drawn[0], 1e-9 * r.drawn[0]) << "run " << r.index;
    EXPECT_EQ(r.pass, r.drawn[0] <= 2.5);
  }
}

// Bit-identical results whatever the number of threads (records compared without wall times).
TEST(MonteCarloStudy, IndependentOfTheSplitOverThreads) {
  const mc::Study s = mc::read_study(ConfigNode::load_file(fixture("drop.yaml")), model_registry());
  const auto one = mc::run_all(s, 1), three = mc::run_all(s, 3);
  EXPECT_EQ(mc::runs_csv(s, one), mc::runs_csv(s, three));
  EXPECT_EQ(mc::summary(s, one).dump(), mc::summary(s, three).dump());
  // the record survives the MPI text form exactly
  mc::RunRecord r = mc::decode(mc::encode(one[5]));
  EXPECT_EQ(mc::encode(r), mc::encode(one[5]));
}

// A rejected value fails that run (recorded with the loader's message), not the study.
TEST(MonteCarloStudy, RejectedValueFailsOnlyItsRun) {
  const mc::Study s = mc::read_study(ConfigNode::load_file(fixture("bad_mass.yaml")), model_registry());
  const auto runs = mc::run_all(s, 2);
  std::size_t failed = 0;
  for (const auto& r : runs) {
    if (r.drawn[0] < 0) {
      EXPECT_TRUE(r.failed);
      EXPECT_FALSE(r.pass);
      EXPECT_NE(r.stop_reason.find("mass_properties.mass"), std::string::npos) << r.stop_reason;
      ++failed;
    } else {
      EXPECT_FALSE(r.failed) << r.stop_reason;
    }
  }
  EXPECT_GT(failed, 0u);
  EXPECT_LT(failed, runs.size());
  const auto j = mc::summary(s, runs);
  EXPECT_EQ(j["failed"].get<std::size_t>(), failed);
  EXPECT_NE(mc::runs_csv(s, runs).find(",failed,"), std::string::npos);
}

// A path naming no field: InputError naming the study file, the line and the path.
TEST(MonteCarloStudy, BadPathNamesFileLineAndPath) {
  try {
    mc::read_study(ConfigNode::load_file(fixture("bad_path.yaml")), model_registry());
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad_path.yaml:10"), std::string::npos) << m;
    EXPECT_NE(m.find("mass_properties.mas"), std::string::npos) << m;
    EXPECT_NE(m.find("body.yaml"), std::string::npos) << m;
  }
}

// Edits keep the line of the value they replace, so a rejected value is reported where it is.
TEST(MonteCarloStudy, EditedValueKeepsItsLine) {
  const mc::ConfigEdits edits = {{fixture("body.yaml"), "mass_properties.mass", "-3 kg"}};
  const ConfigNode v = mc::load_file_with_edits(fixture("body.yaml"), edits);
  EXPECT_EQ(v["mass_properties"]["mass"].raw().Scalar(), "-3 kg");
  EXPECT_NE(v["mass_properties"]["mass"].where().find("body.yaml:7"), std::string::npos) << v["mass_properties"]["mass"].where();
}
