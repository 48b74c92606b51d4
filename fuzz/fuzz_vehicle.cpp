// Fuzz target: every vehicle type's loader (dispatch on `type:`).
#include "fdyn/vehicle/vehicle.hpp"
#include "fuzz_common.hpp"
#include "fdyn/models/registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fdyn::fuzz::run_loader(data, size, [](const fdyn::ConfigNode& root) { fdyn::load_vehicle(root); });
}
