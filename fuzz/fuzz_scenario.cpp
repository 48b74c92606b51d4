// Fuzz target: the scenario loader (run from the repository root so that `vehicle:` paths such
// as data/vehicles/sphere.yaml resolve).
#include "fdyn/sim/scenario.hpp"
#include "fuzz_common.hpp"
#include "fdyn/models/registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fdyn::fuzz::run_loader(data, size, [](const fdyn::ConfigNode& root) {
    if (!root.is_map()) return;
    fdyn::load_scenario(root);
  });
}
