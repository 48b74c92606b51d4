//! The model kit of vehicle type `tiltrotor` (models/registry.cpp lists it): the paper-000
//! vehicle, its autopilot (controller type `tiltrotor_autopilot`), its trim specification and
//! its 3D model, its extra sub-command `fdyn trim-map` (the conversion corridor).
#include "fdyn/models/registry.hpp"
#include "fdyn/models/tiltrotor/tiltrotor.hpp"
#include "fdyn/models/tiltrotor/tiltrotor_autopilot.hpp"
#include "fdyn/models/tiltrotor/tiltrotor_trim_spec.hpp"

namespace fdyn {

void register_tiltrotor_commands(CLI::App& app, CommandAction& action, const CommandContext& ctx);  // tiltrotor_commands.cpp

ModelKit tiltrotor_kit() {
  ModelKit k{"tiltrotor", "paper-000 tiltrotor: two blade-element rotors on tilting nacelles, wing, tails, fuselage",
             &load_tiltrotor};
  k.controllers = {{"tiltrotor_autopilot", "paper-000 autopilot: speed, height, heading and nacelle channels",
                    &load_tiltrotor_autopilot}};
  k.acmi_model = "Air+Rotorcraft";
  static const TiltrotorTrim trim;  // stateless, shared by all threads
  k.trim = &trim;
  k.commands = &register_tiltrotor_commands;
  return k;
}

}  // namespace fdyn
