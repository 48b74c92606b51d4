// sim/stepper (the run loop advanced from outside) against simulate(): advancing to the run's
// output instants must give the same states and outputs bit for bit, with and without
// controllers (the stepper's cuts at controller samples are the runner's).
#include <gtest/gtest.h>

#include "fdyn/io/errors.hpp"
#include "fdyn/models/registry.hpp"
#include "fdyn/sim/scenario.hpp"
#include "fdyn/sim/stepper.hpp"
#include "../support/test_util.hpp"

namespace fdyn {
namespace {

void expect_same_as_run(const Scenario& s) {
  const RunResult r = simulate(*s.vehicle, s.environment, s.x0, s.u0, s.controllers, s.run);
  Stepper st(s.vehicle, s.environment, s.controllers, s.run.integrator, s.run.stop_below_height);
  st.reset(s.run.t0, s.x0, s.u0);
  const std::size_t ny = s.vehicle->outputs().size();
  for (std::size_t k = 0; k < r.history.rows(); ++k) {
    if (k > 0) st.advance_to(s.run.t0 + static_cast<double>(k) * s.run.output_period);
    ASSERT_EQ(st.t(), r.history.at(k, 0)) << "row " << k;
    const Vec& y = st.outputs();
    for (std::size_t i = 0; i < ny; ++i)
      ASSERT_EQ(y[static_cast<Eigen::Index>(i)], r.history.at(k, 1 + i)) << "row " << k << " output " << s.vehicle->outputs()[i].name;
  }
  EXPECT_EQ(st.state(), r.x_final);
  EXPECT_EQ(st.inputs(), r.u_final);
  EXPECT_EQ(st.stats().steps, r.stats.steps);
}

TEST(Stepper, SphereDropEqualsRunBitForBit) {
  test::TempDir tmp;
  const auto f = tmp.write("s.yaml", "vehicle: " + test::source_path("data/vehicles/sphere.yaml").string() +
                                         "\nduration: 3\noutput_rate: 20\nintegrator: {method: dopri5, rtol: 1e-9}\n"
                                         "initial: {position_g: [0, 3000, 0], velocity_g: [20, 0, 0]}\n");
  expect_same_as_run(load_scenario(f));
}

TEST(Stepper, TiltrotorWithAutopilotEqualsRunBitForBit) {
  Scenario s = load_scenario(test::source_path("data/scenarios/tiltrotor_case5_hover_climb.yaml"));
  s.run.duration = 0.2;
  expect_same_as_run(s);
}

TEST(Stepper, StopsAtTheStopHeightAndChecksTheState) {
  test::TempDir tmp;
  const auto f = tmp.write("s.yaml", "vehicle: " + test::source_path("data/vehicles/sphere.yaml").string() +
                                         "\nduration: 10\nstop_when: {height_below: 0}\n"
                                         "initial: {position_g: [0, 3, 0]}\n");
  const Scenario s = load_scenario(f);
  Stepper st(s.vehicle, s.environment, s.controllers, s.run.integrator, s.run.stop_below_height);
  st.reset(0.0, s.x0, s.u0);
  // Free fall from 3 m reaches the ground after sqrt(2 h / g) = 0.78 s.
  EXPECT_TRUE(st.advance_to(0.7));
  EXPECT_FALSE(st.advance_to(0.9));
  EXPECT_TRUE(st.stopped());
  EXPECT_NE(st.stop_reason().find("height fell below 0 m"), std::string::npos);
  Vec bad = s.x0;
  bad[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(st.reset(0.0, bad, s.u0), NumericalError);
  EXPECT_THROW(st.set_inputs(Vec(s.u0.size() + 1)), InputError);
}

}  // namespace
}  // namespace fdyn
