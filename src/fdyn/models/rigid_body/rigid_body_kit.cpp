//! The model kit of vehicle type `rigid_body` (models/registry.cpp lists it).
#include "fdyn/models/registry.hpp"
#include "fdyn/models/rigid_body/earth_centred.hpp"
#include "fdyn/models/rigid_body/rigid_body_trim.hpp"
#include "fdyn/models/rigid_body/rigid_body_vehicle.hpp"

namespace fdyn {

ModelKit rigid_body_kit() {
  ModelKit k{"rigid_body", "generic 6-DOF rigid body with constant or tabulated aerodynamics", &load_rigid_body_vehicle};
  k.acmi_model = "Air+FixedWing";
  static const RigidBodyTrim trim;  // stateless, shared by all threads
  k.trim = &trim;
  k.earth_centred = &make_earth_centred;
  return k;
}

}  // namespace fdyn
