#pragma once
//! Generic trim entry of `high_alpha_longitudinal`: balanced level flight at (speed, height) —
//! the study's point B — solved by the study's own trim_level_flight (unknowns alpha, stabilizer
//! phi, thrust; residuals dV/dt, dalpha/dt, domega_z/dt; x_sep on its steady value x0(alpha)),
//! so the command and the study share one solver. Linearization: the study's 6th-order chart
//! (V, alpha, omega_z, theta, x_sep, H; the horizontal distance dropped) and step rule.
#include "fdyn/analysis/trim_spec.hpp"

namespace fdyn {

class HighAlphaTrim final : public TrimSpecification {
 public:
  std::vector<std::string> condition_keys() const override;
  VehicleTrim trim(const Vehicle& v, const Environment& env, const ConfigNode& condition,
                   const TrimRequest& r) const override;
  LinearizationChart chart(const Vehicle& v) const override;
  LinearModel linearize(const Vehicle& v, const VehicleTrim& t, const LinearizeRequest& r) const override;
};

}  // namespace fdyn
