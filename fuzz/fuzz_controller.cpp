// Fuzz target: the block-diagram controller loader, against the shipped sphere vehicle (its
// inputs thrust, delta_e, delta_a, delta_r and its output columns). Run from the repository root.
#include "fdyn/control/block_diagram.hpp"
#include "fdyn/vehicle/vehicle.hpp"
#include "fuzz_common.hpp"
#include "fdyn/models/registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const fdyn::VehiclePtr vehicle = fdyn::load_vehicle(std::filesystem::path("data/vehicles/sphere.yaml"));
  return fdyn::fuzz::run_loader(data, size, [](const fdyn::ConfigNode& root) {
    if (!root.is_map()) return;
    (void)fdyn::load_block_diagram(root, *vehicle);
  });
}
