#pragma once
//! The shipped model registry: the composition root that lists every vehicle type (its model
//! kit) and every study type of the fdyn program. Each model folder under models/ defines its
//! kit function; registry.cpp lists them, one line each. Programs (apps/, tests, benchmarks)
//! pass model_registry() down to sim/ by const reference.
#include <filesystem>

#include "fdyn/analysis/trim_spec.hpp"
#include "fdyn/sim/model_registry.hpp"
#include "fdyn/sim/scenario.hpp"

namespace fdyn {

//! The registry of the shipped models, built once (immutable, function-local static).
const ModelRegistry& model_registry();
//! The trim specification of a loaded vehicle's type in the shipped registry (InputError if none).
const TrimSpecification& trim_specification(const Vehicle& v);

// One kit per model folder (defined in models/<folder>/<folder>_kit.cpp).
ModelKit rigid_body_kit();
ModelKit high_alpha_kit();
ModelKit tiltrotor_kit();
// Study types (defined in their model folder).
StudyType high_alpha_study_type();

// Conveniences with the shipped registry.
inline VehiclePtr load_vehicle(const std::filesystem::path& file) { return model_registry().load_vehicle(file); }
inline VehiclePtr load_vehicle(const ConfigNode& root) { return model_registry().load_vehicle(root); }
inline Scenario load_scenario(const std::filesystem::path& file) { return load_scenario(file, model_registry()); }
inline Scenario load_scenario(const ConfigNode& root) { return load_scenario(root, model_registry()); }

}  // namespace fdyn
