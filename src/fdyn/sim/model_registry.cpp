#include "fdyn/sim/model_registry.hpp"

#include "fdyn/io/errors.hpp"

#include <set>
#include <stdexcept>

#include "fdyn/control/block_diagram.hpp"

namespace fdyn {

namespace {
std::string known_list(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}
std::string nearest_hint(const std::vector<std::string>& names, const std::string& s) {
  for (const auto& n : names)
    if (edit_distance(n, s) <= 3) return " (did you mean '" + n + "'?)";
  return "";
}
}  // namespace

ModelRegistry::ModelRegistry(std::vector<ModelKit> vehicles, std::vector<StudyType> studies)
    : vehicles_(std::move(vehicles)), studies_(std::move(studies)) {
  std::set<std::string> seen, controllers{"block_diagram"};
  for (const auto& k : vehicles_) {
    if (!k.name || !k.description || !k.load) throw std::logic_error("model kit without name, description or loader");
    if (!seen.insert(k.name).second) throw std::logic_error(std::string("model kit '") + k.name + "' registered twice");
    for (const auto& c : k.controllers)
      if (!c.type || !c.load || !controllers.insert(c.type).second)
        throw std::logic_error(std::string("model kit '") + k.name + "': controller type missing or registered twice");
  }
  std::set<std::string> study_names;
  for (const auto& s : studies_)
    if (!s.name || !s.run || !study_names.insert(s.name).second) throw std::logic_error("study type missing or registered twice");
}

const TrimSpecification& ModelRegistry::trim_specification(const Vehicle& vehicle) const {
  const ModelKit& kit = kit_of(vehicle);
  if (kit.trim) return *kit.trim;
  std::string list;
  for (const auto& k : vehicles_)
    if (k.trim) list += (list.empty() ? "" : ", ") + std::string(k.name);
  throw InputError("vehicle type '" + vehicle.type() + "' has no trim specification (types with one: " + list + ")");
}

const ModelKit* ModelRegistry::find(std::string_view type) const {
  for (const auto& k : vehicles_)
    if (type == k.name) return &k;
  return nullptr;
}

const ModelKit& ModelRegistry::kit_of(const Vehicle& vehicle) const {
  if (const ModelKit* k = find(vehicle.type())) return *k;
  throw std::logic_error("vehicle type '" + vehicle.type() + "' is not in the model registry");
}

const StudyType* ModelRegistry::find_study(std::string_view name) const {
  for (const auto& s : studies_)
    if (name == s.name) return &s;
  return nullptr;
}

VehiclePtr ModelRegistry::load_vehicle(const std::filesystem::path& file) const {
  return load_vehicle(ConfigNode::load_file(file));
}

VehiclePtr ModelRegistry::load_vehicle(const ConfigNode& root) const {
  if (!root.is_map()) root.fail("a mapping of vehicle fields");
  const std::string type = root["type"].string();
  if (const ModelKit* k = find(type)) return k->load(root);
  std::vector<std::string> names;
  for (const auto& k : vehicles_) names.push_back(k.name);
  throw InputError(root["type"].where() + ": field 'type': unknown vehicle type '" + type + "'" +
                   nearest_hint(names, type) + "; known types: " + known_list(names));
}

std::shared_ptr<const Controller> ModelRegistry::load_controller(const std::filesystem::path& file,
                                                                 const Vehicle& vehicle,
                                                                 const std::optional<ConfigNode>& commands) const {
  return load_controller(ConfigNode::load_file(file), vehicle, commands);
}

std::shared_ptr<const Controller> ModelRegistry::load_controller(const ConfigNode& root, const Vehicle& vehicle,
                                                                 const std::optional<ConfigNode>& commands) const {
  const std::string type = root.is_map() ? root.string_or("type", "block_diagram") : "block_diagram";
  if (type == "block_diagram") return load_block_diagram(root, vehicle, commands);
  std::vector<std::string> names{"block_diagram"};
  for (const auto& k : vehicles_)
    for (const auto& c : k.controllers) {
      if (type == c.type) return c.load(root, vehicle, commands);
      names.push_back(c.type);
    }
  throw InputError(root["type"].where() + ": field 'type': unknown controller type '" + type + "'" +
                   nearest_hint(names, type) + "; known types: " + known_list(names));
}

}  // namespace fdyn
