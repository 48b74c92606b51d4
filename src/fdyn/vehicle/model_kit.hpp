#pragma once
//! The model kit: what one vehicle type brings to fdyn, in one entry of the model registry
//! (models/registry.cpp). The generic layers (sim/, analysis/, output/, apps/) reach a vehicle
//! type only through its kit and the Vehicle / Controller interfaces; they never include a
//! model's header or compare a type name. See docs/architecture.md.
//!
//! A kit is a plain immutable value: function pointers and strings, no state.
#include <filesystem>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fdyn/env/earth.hpp"
#include "fdyn/env/environment.hpp"
#include "fdyn/io/geo.hpp"
#include "fdyn/io/config.hpp"
#include "fdyn/vehicle/controller.hpp"
#include "fdyn/vehicle/vehicle.hpp"

namespace CLI {
class App;  // CLI11; only the command-line program calls a kit's `commands` registrar
}

namespace fdyn {

//! Builds and validates a vehicle from its parsed file (the file's `type:` selected the kit).
using VehicleLoader = VehiclePtr (*)(const ConfigNode& root);

//! A controller type provided by a kit, selected by the `type:` field of a scenario's
//! `controller:` file (a file without `type:` is a generic block diagram, control/).
struct ControllerType {
  const char* type;         //!< the `type:` value, e.g. "tiltrotor_autopilot"
  const char* description;  //!< one line for docs and error messages
  //! Loads the (parsed) controller file for `vehicle`; `commands` is the scenario's `commands:` block.
  std::shared_ptr<const Controller> (*load)(const ConfigNode& root, const Vehicle& vehicle,
                                            const std::optional<ConfigNode>& commands);
};

//! Extra sub-commands of a vehicle type (e.g. the tiltrotor's `trim-map`): adds them to the
//! command-line program `app`; the chosen one stores its action (returning the exit code).
using CommandAction = std::function<int()>;
//! What the command line hands a kit's sub-commands: the process's interrupt flag (set by
//! SIGINT/SIGTERM). Every long command polls it, then exits 130 with nothing under a final name.
struct CommandContext {
  const std::atomic<bool>* interrupt = nullptr;
  bool interrupted() const { return interrupt && interrupt->load(); }
};
using CommandRegistrar = void (*)(CLI::App& app, CommandAction& action, const CommandContext& ctx);

//! Wraps a loaded vehicle for flight over a round Earth (env/earth.hpp): the state integrated in
//! the Earth-centred frame, the vehicle's own forces evaluated in the local north/up/east axes.
using EarthCentredWrapper = VehiclePtr (*)(VehiclePtr vehicle, const Earth& earth, const GeoOrigin& origin,
                                           bool initial_rates_wrt_earth);

// The generic trim and linearization description of a type (analysis/trim_spec.hpp).
class TrimSpecification;

struct ModelKit {
  const char* name;         //!< the `type:` of its vehicle files; Vehicle::type() returns it
  const char* description;  //!< one line for `fdyn` help, docs and "unknown type" errors
  VehicleLoader load;
  //! Controller types this vehicle type provides (none: block diagrams only).
  std::vector<ControllerType> controllers = {};
  //! Tacview object type of its 3D model in trajectory.acmi ("Air+FixedWing", "Air+Rotorcraft").
  const char* acmi_model = "Air+FixedWing";
  //! Optional extra sub-commands (nullptr: none).
  CommandRegistrar commands = nullptr;
  //! Optional: the type's trim specification (analysis/trim_spec.hpp): which unknowns (attitude,
  //! controls, fast states such as flapping, inflow, engine) and which residuals for a flight
  //! condition, and its linearization chart (how the state maps to a minimal coordinate set, e.g.
  //! a quaternion to three angles). Serves `fdyn trim`, `fdyn linearize` and `initial: {trim:}`.
  //! A stateless object shared by all threads; nullptr: the type cannot be trimmed.
  const TrimSpecification* trim = nullptr;
  //! Optional: flight over a round Earth (`environment: {earth: ...}`); nullptr: flat Earth only.
  EarthCentredWrapper earth_centred = nullptr;
};

}  // namespace fdyn
