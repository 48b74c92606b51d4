// Block-diagram blocks for guidance and mode logic (function, unwrap, rotate2d, sample_hold,
// route, timed command segments, tables from another file, actuator `saturated` port): each
// against an analytic expectation, and their input errors (file:line, field, what was expected).
#include "fdyn/build_info.hpp"
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "fdyn/control/block_diagram.hpp"
#include "../support/test_util.hpp"

using namespace fdyn;

namespace {
//! A vehicle whose 16 standard outputs are whatever the test puts in `y` (no dynamics).
class Probe final : public Vehicle {
 public:
  Probe() : in_{{"u0", "1"}, {"u1", "1"}} {}
  std::string type() const override { return "probe"; }
  std::string name() const override { return "probe"; }
  const std::vector<Signal>& states() const override { return st_; }
  const std::vector<Signal>& inputs() const override { return in_; }
  const std::vector<Signal>& outputs() const override { return standard_output_signals(); }
  Vec initial_state(const InitialCondition&, const Environment&) const override { return Vec::Zero(1); }
  Vec default_input() const override { return Vec::Zero(2); }
  void derivatives(double, const Vec&, const Vec&, const Environment&, Vec& xd) const override { xd = Vec::Zero(1); }
  void output(double, const Vec&, const Vec&, const Environment&, Vec& y) const override { y = Vec::Zero(kStandardOutputCount); }

 private:
  std::vector<Signal> st_{{"x", "1"}}, in_;
};

// Standard output indices (vehicle/vehicle.hpp order).
constexpr int kXg = 0, kZg = 2, kV = 6, kPsi = 10;

struct Diagram {
  std::shared_ptr<const BlockDiagram> c;
  Vec z, u = Vec::Zero(2), x = Vec::Zero(1);
  Diagram(const std::string& yaml, const Vec& y0, const char* ov = nullptr, const std::string& file = "blocks.yaml") {
    static const Probe probe;
    const auto n = ConfigNode::parse_string(yaml, file);
    std::optional<ConfigNode> o;
    if (ov) o = ConfigNode::parse_string(ov, "scn.yaml")["c"];
    c = load_block_diagram(n, probe, o);
    z = c->initial_state(0.0, x, y0, u);
  }
  void step(double t, const Vec& y) { c->update(t, x, y, z, u); }
  double operator[](const std::string& s) const { return c->signal(z, s); }
};

Vec outputs() { return Vec::Zero(kStandardOutputCount); }

void expect_error(const std::string& yaml, const std::string& fragment, const char* ov = nullptr,
                  const std::string& file = "bad.yaml") {
  try {
    Diagram r(yaml, outputs(), ov, file);
    ADD_FAILURE() << "no error for:\n" << yaml;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(ov ? "scn.yaml:" : "bad.yaml:"), std::string::npos) << e.what();
  }
}

const std::string kHead = "rate: 100 Hz\noutputs: [{input: u0, signal: a}]\nblocks:\n";
}  // namespace

TEST(ControlBlocks, FunctionsGiveTheirClosedForms) {
  Diagram r(kHead + R"(
  - {name: a, type: constant, value: 30}
  - {name: b, type: constant, value: 350}
  - {name: three, type: constant, value: 3}
  - {name: four, type: constant, value: 4}
  - {name: s, type: function, op: sin, input: a}                    # deg by default
  - {name: sr, type: function, op: sin, input: a, angles: rad}
  - {name: at, type: function, op: atan2, inputs: [three, four]}
  - {name: w, type: function, op: wrap, input: b, period: 360}
  - {name: h, type: function, op: hypot, inputs: [three, four]}
  - {name: d, type: function, op: divide, inputs: [three, four]}
  - {name: mn, type: function, op: min, inputs: [three, four]}
  - {name: sg, type: function, op: sign, input: w}
  - {name: p, type: function, op: pow, inputs: [three, four]}
)", outputs());
  EXPECT_NEAR(r["s"], 0.5, 1e-15);
  EXPECT_NEAR(r["sr"], std::sin(30.0), 1e-15);
  EXPECT_NEAR(r["at"], std::atan2(3.0, 4.0) * 180.0 / kPi, 1e-12);  // 36.87 deg
  EXPECT_NEAR(r["w"], -10.0, 1e-12);
  EXPECT_DOUBLE_EQ(r["h"], 5.0);
  EXPECT_DOUBLE_EQ(r["d"], 0.75);
  EXPECT_DOUBLE_EQ(r["mn"], 3.0);
  EXPECT_DOUBLE_EQ(r["sg"], -1.0);
  EXPECT_DOUBLE_EQ(r["p"], 81.0);
}

TEST(ControlBlocks, UnwrapContinuesThroughPlusMinus180AndRotate2dGivesTheHeadingFrame) {
  Diagram r(kHead + R"(
  - {name: a, type: unwrap, input: psi}
  - {name: vn, type: constant, value: 10}
  - {name: ve, type: constant, value: 0}
  - {name: vh, type: rotate2d, inputs: [vn, ve], angle: psi}
)", outputs());
  // psi runs 170 -> 190 deg as the vehicle reports it (wrapped to -170 past 180)
  Vec y = outputs();
  for (int k = 0; k <= 20; ++k) {
    const double psi = 170.0 + k;
    y(kPsi) = std::remainder(psi, 360.0);
    r.step(0.01 * k, y);
    EXPECT_NEAR(r["a"], psi, 1e-12) << k;
  }
  // heading frame at psi: forward = n cos psi - e sin psi, right = n sin psi + e cos psi
  const double p = deg2rad(std::remainder(190.0, 360.0));
  EXPECT_NEAR(r["vh"], 10.0 * std::cos(p), 1e-12);
  EXPECT_NEAR(r["vh.right"], 10.0 * std::sin(p), 1e-12);
}

TEST(ControlBlocks, SampleHoldCapturesAtTheRisingEdgeAndSegmentsAreSticky) {
  Diagram r(kHead + R"(
  - {name: a, type: sample_hold, input: x_g, control: hold}
commands:
  hold: {segments: [{at: 0.05 s, value: 1}, {at: 0.1 s, value: 0}]}
  v: {value: 3, unit: m/s, segments: [{at: 0.02 s, value: 36 km/h}, {at: 0.04 s, value: 5 m/s}]}
)", outputs());
  Vec y = outputs();
  for (int k = 0; k <= 15; ++k) {
    const double t = 0.01 * k;
    y(kXg) = 100.0 * t;  // x_g = 100 t
    r.step(t, y);
    if (k < 5 || k >= 10) EXPECT_NEAR(r["a"], 100.0 * t, 1e-12) << k;  // tracks
    else EXPECT_NEAR(r["a"], 5.0, 1e-12) << k;                          // held at t = 0.05 s
    const double v = k < 2 ? 3.0 : k < 4 ? 10.0 : 5.0;                   // 36 km/h = 10 m/s
    EXPECT_NEAR(r["v"], v, 1e-12) << k;
  }
}

TEST(ControlBlocks, RouteCrossTrackCourseAndTurnAnticipation) {
  // A leg north along east = 0, then west; at 50 m/s and a 20 deg switch bank the turn radius
  // is R = V^2/(g tan 20 deg) = 700.4 m and the 90 deg turn starts R tan 45 deg before the corner.
  const std::string yaml = kHead + R"(
  - {name: a, type: constant, value: 0}
  - name: nav
    type: route
    inputs: [x_g, z_g, V]
    active: on
    switch_bank: 20 deg
    settle_time: 0.05 s
    cross_track_gain: 0.1
    initial: {nacelle: 90 deg}
    waypoints:
      - {north: 0, east: 0}
      - {north: 5000, east: 0, nacelle: 0 deg}
      - {north: 5000, east: -3000}
commands:
  on: {segments: [{at: 0.02 s, value: 1}]}
)";
  Diagram r(yaml, outputs());
  Vec y = outputs();
  y(kV) = 50.0;
  y(kZg) = 20.0;  // 20 m east of the leg = right of a northbound leg
  r.step(0.0, y);
  EXPECT_EQ(r["nav.leg"], -1.0);  // not active yet
  EXPECT_EQ(r["nav.cross_track"], 0.0);
  r.step(0.02, y);
  EXPECT_EQ(r["nav.leg"], 0.0);
  EXPECT_NEAR(r["nav.cross_track"], 20.0, 1e-12);
  EXPECT_NEAR(r["nav"], rad2deg(std::atan(deg2rad(0.1) * 20.0)), 1e-12);  // course 0 + atan(k xt)
  EXPECT_EQ(r["nav.cross_track_settled"], 0.0);  // the leg has just started
  r.step(0.08, y);
  EXPECT_NEAR(r["nav.cross_track_settled"], 20.0, 1e-12);
  EXPECT_EQ(r["nav.nacelle"], 90.0);
  const double R = 2500.0 / (9.80665 * std::tan(deg2rad(20.0)));
  y(kZg) = 0.0;
  y(kXg) = 5000.0 - R - 1.0;  // 1 m before the anticipation point: still leg 0
  r.step(0.1, y);
  EXPECT_EQ(r["nav.leg"], 0.0);
  y(kXg) = 5000.0 - R + 1.0;  // past it: leg 1 (west, course +90 deg in GOST), its waypoint's nacelle
  r.step(0.11, y);
  EXPECT_EQ(r["nav.leg"], 1.0);
  EXPECT_EQ(r["nav.nacelle"], 0.0);
  // on leg 1 (from (5000, 0) to (5000, -3000)): cross-track + right of the westbound leg = north
  EXPECT_NEAR(r["nav.cross_track"], -(R - 1.0), 1e-9);
  EXPECT_NEAR(r["nav"], 90.0 + rad2deg(std::atan(deg2rad(0.1) * -(R - 1.0))), 1e-9);
  // a scenario's waypoints replace the file's
  Diagram s(yaml, outputs(), "c: {nav: {waypoints: [{north: 0, east: 0}, {north: 0, east: 1000}]}}");
  y(kXg) = 30.0;
  y(kZg) = 0.0;
  s.step(0.02, y);
  // an eastbound leg: course -90 deg (GOST), 30 m north of it is left: cross-track -30 m
  EXPECT_NEAR(s["nav.cross_track"], -30.0, 1e-12);
  EXPECT_NEAR(s["nav"], -90.0 + rad2deg(std::atan(deg2rad(0.1) * -30.0)), 1e-12);
}

TEST(ControlBlocks, TablesFromAnotherFileInTheirUnitsAndActuatorSaturation) {
  test::TempDir d;
  std::ofstream(d.path() / "tables.yaml") << "trim:\n  theta:\n    x: [0 deg, 90 deg]\n    y: [0 km/h, 360 km/h]\n"
                                             "    values: [[0 deg, 10 deg], [20 deg, 30 deg]]\n"
                                             "  gain:\n    x: [0 deg, 90 deg]\n    y: [1, 3]\n";
  const std::string yaml = kHead + R"(
  - {name: a, type: constant, value: 0}
  - {name: d, type: constant, value: 45}
  - {name: v, type: constant, value: 50}
  - {name: t, type: lookup2d, inputs: [d, v], units: [deg, m/s, deg], table_from: {file: tables.yaml, path: trim.theta}}
  - {name: k, type: lookup1d, input: d, units: [deg, "1"], table_from: {file: tables.yaml, path: trim.gain}}
  - {name: t2, type: lookup2d, inputs: [d, v], units: [deg, m/s, deg], table_from: {file: tables.yaml, path: trim.theta}}
  - {name: big, type: constant, value: 50}
  - {name: act, type: actuator, input: big, min: -20, max: 20}
)";
  std::ofstream(d.path() / "c.yaml") << yaml;
  static const Probe probe;
  const auto c = load_block_diagram_file(d.path() / "c.yaml", probe);
  Vec x = Vec::Zero(1), u = Vec::Zero(2), z = c->initial_state(0.0, x, outputs(), u);
  // bilinear: delta 45 of 90 -> 0.5, V 50 of 100 m/s -> 0.5: (0 + 10 + 20 + 30) / 4 = 15 deg
  EXPECT_NEAR(c->signal(z, "t"), 15.0, 1e-12);
  // the file is read once for its three tables; each finds its own path (45 of 90 deg: 1 + 2 * 0.5)
  EXPECT_NEAR(c->signal(z, "k"), 2.0, 1e-12);
  EXPECT_NEAR(c->signal(z, "t2"), 15.0, 1e-12);
  c->update(0.0, x, outputs(), z, u);
  EXPECT_EQ(c->signal(z, "act.saturated"), 1.0);
  // A path the other file does not have: the field, the file and the path are named.
  const std::string bad = kHead + "  - {name: t, type: lookup1d, input: V, table_from: {file: tables.yaml, path: trim.thet}}\n";
  for (const char* fragment : {"table_from.path", "tables.yaml", "trim.thet"})
    expect_error(bad, fragment, nullptr, (d.path() / "bad.yaml").string());
}

TEST(ControlBlocks, BadInputNamesTheFieldAndWhatWasExpected) {
  expect_error(kHead + "  - {name: a, type: function, op: sine, input: V}\n", "did you mean 'sin'");
  expect_error(kHead + "  - {name: a, type: function, op: atan2, input: V}\n", "two inputs");
  expect_error(kHead + "  - {name: a, type: function, op: abs, input: V, angles: deg}\n", "trigonometric");
  expect_error(kHead + "  - {name: a, type: function, op: sin, input: V, period: 3}\n", "op: wrap");
  expect_error(kHead + "  - {name: a, type: rotate2d, inputs: [V, H]}\n", "angle'");
  expect_error(kHead + "  - {name: a, type: sample_hold, input: V}\n", "control'");
  const std::string route = kHead + "  - {name: a, type: route, inputs: [x_g, z_g, V], switch_bank: 20 deg, cross_track_gain: 0.1, ";
  expect_error(route + "waypoints: [{north: 0, east: 0}, {north: 0, east: 0}]}\n", "zero length");
  expect_error(route + "waypoints: [{north: 0, east: 0}]}\n", "waypoints");
  expect_error(route + "waypoints: [{north: 0, east: 0}, {north: 9, easting: 0}]}\n", "easting");
  expect_error(kHead + "  - {name: a, type: route, inputs: [x_g, z_g, V], switch_bank: 90 deg, cross_track_gain: 0.1, "
                       "waypoints: [{north: 0, east: 0}, {north: 1, east: 0}]}\n",
               "switch_bank");
  expect_error(kHead + "  - {name: a, type: constant, value: 1}\ncommands:\n  c: {segments: [{at: 2 s, value: 1}, {at: 1 s, value: 2}]}\n",
               "increasing order");
  expect_error(kHead + "  - {name: a, type: constant, value: 1}\ncommands:\n  c: {segments: [{at: 1 s, value: 1}], step: {time: 1, from: 0, to: 1}}\n",
               "either 'segments'");
  expect_error(kHead + "  - {name: a, type: lookup2d, inputs: [V, H], table_from: {file: nowhere.yaml, path: x}}\n",
               "an existing file");
  expect_error(kHead + "  - {name: a, type: lookup1d, input: V, units: [m/s, furlong], table: {x: [0, 1], y: [0, 1]}}\n",
               "a unit such as");
  expect_error(kHead + "  - {name: a, type: constant, value: 1}\ncommands:\n  c: 1\n", "unknown field",
               "c: {nav: {waypoints: []}}");
}

// A diagram declares the leading output columns it reads (Controller::output_columns_read): the
// runner evaluates only the vehicle's cheap outputs when they cover them.
TEST(ControlBlocks, DeclaresTheOutputColumnsItReads) {
  class WithNacelle final : public Vehicle {
   public:
    std::string type() const override { return "probe"; }
    std::string name() const override { return "probe"; }
    const std::vector<Signal>& states() const override { return st_; }
    const std::vector<Signal>& inputs() const override { return in_; }
    const std::vector<Signal>& outputs() const override { return out_; }
    Vec initial_state(const InitialCondition&, const Environment&) const override { return Vec::Zero(1); }
    Vec default_input() const override { return Vec::Zero(2); }
    void derivatives(double, const Vec&, const Vec&, const Environment&, Vec& xd) const override { xd = Vec::Zero(1); }
    void output(double, const Vec&, const Vec&, const Environment&, Vec& y) const override {
      y = Vec::Zero(kStandardOutputCount + 1);
    }

   private:
    std::vector<Signal> st_{{"x", "1"}}, in_{{"u0", "1"}, {"u1", "1"}};
    std::vector<Signal> out_ = [] {
      std::vector<Signal> o = standard_output_signals();
      o.push_back({"delta", "deg", "nacelle angle"});
      return o;
    }();
  };
  static const WithNacelle v;
  const auto load = [](const std::string& blocks) {
    return load_block_diagram(ConfigNode::parse_string(kHead + blocks, "c.yaml"), v, std::nullopt);
  };
  const int theta = v.output_index("theta");
  EXPECT_EQ(load("  - {name: a, type: gain, input: theta, k: 2}\n")->output_columns_read(), theta + 1);
  EXPECT_EQ(load("  - {name: a, type: gain, input: delta, k: 2}\n")->output_columns_read(), kStandardOutputCount + 1);
  EXPECT_EQ(load("  - {name: a, type: gain, input: delta, k: 2}\n"
                 "  - {name: b, type: gain, input: V, k: 2}\n")->output_columns_read(), kStandardOutputCount + 1);
  EXPECT_LE(theta + 1, v.cheap_output_count());                 // served by the cheap outputs
  EXPECT_GT(kStandardOutputCount + 1, v.cheap_output_count());  // needs the full outputs
}
