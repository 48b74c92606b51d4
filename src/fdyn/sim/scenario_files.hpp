#pragma once
//! Loading a scenario whose vehicle and controller files are read through a caller's function:
//! Monte Carlo runs pass one that applies their dispersions to the parsed files before the
//! loaders validate them (sim/montecarlo.hpp). Defined in sim/scenario.cpp.
#include <filesystem>
#include <functional>

#include "fdyn/sim/model_registry.hpp"
#include "fdyn/sim/scenario.hpp"

namespace fdyn {

//! Reads a file the scenario refers to (its vehicle, its controller).
using ScenarioFileReader = std::function<ConfigNode(const std::filesystem::path&)>;
//! load_scenario(root, models), reading the vehicle and controller files through `read` (an
//! empty function: straight from the disk).
Scenario load_scenario(const ConfigNode& root, const ModelRegistry& models, const ScenarioFileReader& read);

}  // namespace fdyn
