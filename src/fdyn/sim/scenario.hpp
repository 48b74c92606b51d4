#pragma once
//! Scenario files: what to fly. Loaded and validated completely before anything runs.
//!
//!   name: ball_drop                      # optional (default: file stem)
//!   description: "..."
//!   vehicle: ../vehicles/sphere.yaml     # relative to this file
//!   duration: 10                         # [s]
//!   output_rate: 50                      # [Hz]
//!   integrator: {method: rk4, step: 0.001}   # or {method: dopri5, rtol: 1e-8, atol: 1e-10, max_step: 0.1}
//!   environment: {atmosphere: isa, gravity: constant, wind_g: [0, 0, 0]}
//!   geo_origin: {latitude: 55.57, longitude: 38.09, altitude: 150}
//!   initial:
//!     position_g: [0, 1000, 0]           # [m] x north, y height, z east
//!     velocity_b: [50, 0, 0]             # or velocity_g: [...], or airspeed: 100 with alpha:, beta: [deg]
//!     attitude: {theta: 0, psi: 0, gamma: 0}   # [deg]
//!     rates_b: [0, 0, 0]                 # [deg/s]
//!     extra: {x_sep: 0.96}               # vehicle-specific states by name
//!     trim: {speed: 220 km/h, nacelle: 0, height: 100}   # instead of velocity/attitude/rates:
//!                                        # start from the vehicle's trim (its kit's trim hook)
//!   inputs: {...}                        # open-loop schedule (sim/schedule.hpp)
//!   input_rate: 100                      # [Hz]
//!   metrics: [...]                       # sim/metrics.hpp
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "fdyn/env/environment.hpp"
#include "fdyn/io/geo.hpp"
#include "fdyn/vehicle/controller.hpp"
#include "fdyn/sim/metrics.hpp"
#include "fdyn/sim/model_registry.hpp"
#include "fdyn/sim/runner.hpp"
#include "fdyn/vehicle/vehicle.hpp"

namespace fdyn {

struct Scenario {
  std::filesystem::path file;
  std::string name, description;
  std::filesystem::path vehicle_file;
  VehiclePtr vehicle;
  Environment environment;
  GeoOrigin geo_origin;
  InitialCondition initial;
  RunSettings run;
  Vec x0, u0;
  std::vector<std::shared_ptr<const Controller>> controllers;
  std::vector<MetricSpec> metrics;
};

//! Loads a scenario file (and its vehicle, controllers and trim, through the kits of `models`).
//! Throws InputError naming file, field and line.
Scenario load_scenario(const std::filesystem::path& file, const ModelRegistry& models);
//! The same from an already parsed root (used when dispatching between scenarios and studies).
Scenario load_scenario(const ConfigNode& root, const ModelRegistry& models);
InitialCondition read_initial_condition(const ConfigNode& n);

}  // namespace fdyn
