#pragma once
//! The tiltrotor's entry to the generic trim interface: the conditions of read_trim_spec()
//! (speed, nacelle, height, climb_rate, bank, heading, sideslip), solved by trim_tiltrotor()
//! (unchanged: the same unknowns, residuals, limits and results), linearized by
//! linearize_tiltrotor() (its chart: Euler angles for the quaternion, north/east and the
//! azimuth dropped; `--rigid` residualizes the rotor and drive-train states).
#include "fdyn/analysis/trim_spec.hpp"

namespace fdyn {

class TiltrotorTrim final : public TrimSpecification {
 public:
  std::vector<std::string> condition_keys() const override;
  VehicleTrim trim(const Vehicle& v, const Environment& env, const ConfigNode& condition,
                   const TrimRequest& r) const override;
  LinearizationChart chart(const Vehicle& v) const override;
  LinearModel linearize(const Vehicle& v, const VehicleTrim& t, const LinearizeRequest& r) const override;
  std::vector<double> modal_scales(const Vehicle& v, const LinearModel& lm) const override;
  std::string linearization_load_form() const override { return "revolution_average"; }
};

}  // namespace fdyn
