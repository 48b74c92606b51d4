#pragma once
//! The model registry: the vehicle types (model kits, vehicle/model_kit.hpp) and the study types
//! a program knows. It is built once by the program's composition root (models/registry.cpp for
//! the shipped models; a test may build its own) and passed down by const reference: the
//! simulation layer never names a concrete model.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fdyn/sim/study.hpp"
#include "fdyn/vehicle/model_kit.hpp"

namespace fdyn {

class ModelRegistry {
 public:
  ModelRegistry(std::vector<ModelKit> vehicles, std::vector<StudyType> studies);

  const std::vector<ModelKit>& vehicles() const { return vehicles_; }
  const std::vector<StudyType>& studies() const { return studies_; }

  //! The kit of a vehicle type by name, nullptr if unknown.
  const ModelKit* find(std::string_view type) const;
  //! The kit of a loaded vehicle (by Vehicle::type()); throws std::logic_error if the vehicle did
  //! not come from this registry.
  const ModelKit& kit_of(const Vehicle& vehicle) const;
  //! The trim specification of a loaded vehicle's type. Throws InputError naming the types that
  //! have one when this type has none.
  const TrimSpecification& trim_specification(const Vehicle& vehicle) const;
  //! A study type by name, nullptr if unknown.
  const StudyType* find_study(std::string_view name) const;

  //! Loads a vehicle file, dispatching on its `type:` field. Throws InputError (unknown type:
  //! the known ones and the nearest name).
  VehiclePtr load_vehicle(const std::filesystem::path& file) const;
  VehiclePtr load_vehicle(const ConfigNode& root) const;
  //! Loads a controller file for `vehicle` by its `type:` field: a block diagram (no `type:` or
  //! `type: block_diagram`) or a controller type of any kit. Throws InputError.
  std::shared_ptr<const Controller> load_controller(const std::filesystem::path& file, const Vehicle& vehicle,
                                                    const std::optional<ConfigNode>& commands) const;
  //! The same for a parsed controller file (e.g. one with dispersed values, sim/montecarlo.hpp).
  std::shared_ptr<const Controller> load_controller(const ConfigNode& root, const Vehicle& vehicle,
                                                    const std::optional<ConfigNode>& commands) const;

 private:
  std::vector<ModelKit> vehicles_;
  std::vector<StudyType> studies_;
};

}  // namespace fdyn
