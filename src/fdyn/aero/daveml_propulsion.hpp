#pragma once
//! Engine forces and moments from a DAVE-ML model (io/daveml.hpp) with the AIAA S-119 standard
//! variable names, for the rigid-body vehicle (`propulsion: {daveml: FILE}`).
//!
//! Inputs it sets where the model declares them (converted to the model's units):
//! powerLeverAngle (throttle 0..1; `pct` files take 0..100), altitudeMSL or altitudeMsl
//! (geometric height), mach.
//! Outputs it reads (missing ones are 0; at least thrustBodyForce_X must exist):
//! thrustBodyForce_X/_Y/_Z (NED body axes), thrustBodyMoment_Roll/_Pitch/_Yaw (about the centre
//! of mass, NED body axes). The steady-state thrust of the model acts at once (no engine lag).
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "fdyn/io/daveml.hpp"
#include "fdyn/math/types.hpp"

namespace fdyn {

class DavemlPropulsion {
 public:
  //! `overrides`: variables held at a value (file units). Throws InputError.
  DavemlPropulsion(const std::filesystem::path& file, const std::map<std::string, double>& overrides);
  //! Force [N] and moment about the CG [N m], GOST body axes, at throttle 0..1, geometric height
  //! [m] and Mach number.
  void loads(double throttle, double height, double mach, Vec3& force_b, Vec3& moment_b) const;

 private:
  DavemlModel m_;
  struct In {
    int var = -1;
    double scale = 1.0;  // SI -> file units
  };
  In throttle_, height_, mach_;
  std::array<int, 6> out_{-1, -1, -1, -1, -1, -1};  // FX, FY, FZ, L, M, N
  std::array<double, 6> out_scale_{1, 1, 1, 1, 1, 1};  // file units -> SI
  std::vector<std::pair<int, double>> held_;
};

}  // namespace fdyn
