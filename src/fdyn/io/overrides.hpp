#pragma once
//! Changes to a parsed input file before it is read: a value set at a dotted field path
//! ("integrator.step", "initial.position_g", "metrics.0.limit.max"), as `fdyn run --set` and the
//! Python module's `overrides` give them. The changed tree is then validated like the file's own
//! values (units, ranges, unknown fields).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fdyn/io/config.hpp"

namespace fdyn {

//! One step of a dotted field path: a mapping key, or a list index written as a key ("a.2.b") or
//! in brackets ("a[2].b").
struct FieldPathStep {
  std::string key;
  bool bracket = false;  //!< written as [index]
};
//! Splits a field path into its steps; an empty vector for a malformed path (an empty key, an
//! unclosed or empty bracket, a bracket not followed by '.', '[' or the end).
std::vector<FieldPathStep> split_field_path(std::string_view path);
//! The node at a field path below `root` ("a.b.c", "a.2.b", "a[2].b"); nullopt when the path is
//! malformed or a step does not exist (no such key, an index past the list's end).
std::optional<ConfigNode> find_field(const ConfigNode& root, std::string_view path);

//! {"dotted.field.path", value} pairs, applied in the order given.
using Overrides = std::vector<std::pair<std::string, YAML::Node>>;

//! Sets `value` at the dotted `path` of `root` (a list item by its index, "a.2" or "a[2]"; missing
//! mappings on the way are created). `label` names the source in messages ("overrides", "--set"). Throws
//! InputError naming the file and the field for a path that does not fit the file's structure.
void apply_override(const ConfigNode& root, const std::string& path, const YAML::Node& value,
                    const std::string& label = "overrides");

//! Loads `file` and applies `ov` (see apply_override).
ConfigNode load_with_overrides(const std::filesystem::path& file, const Overrides& ov,
                               const std::string& label = "overrides");

//! One `FIELD=VALUE` setting of the command line: the path before the first '=' and the value
//! after it parsed as YAML ("0.01", "220 km/h", "[0, 500, 0]", "{max: 3}"). Throws InputError
//! naming `label` for a setting without '=' or a value that is not valid YAML.
std::pair<std::string, YAML::Node> parse_setting(const std::string& setting, const std::string& label = "--set");

}  // namespace fdyn
