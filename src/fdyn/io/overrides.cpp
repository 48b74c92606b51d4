#include "fdyn/io/overrides.hpp"

#include <cstdlib>

#include "fdyn/io/errors.hpp"

namespace fdyn {

// YAML::Node has reference semantics: the copy `cur` walks and changes the tree `root` holds.
void apply_override(const ConfigNode& root, const std::string& path, const YAML::Node& value, const std::string& label) {
  YAML::Node cur = root.raw();
  std::size_t start = 0;
  std::string done;
  const std::string at = root.file().string() + ": " + label + ": ";
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (key.empty()) throw InputError(at + "'" + path + "' is not a dotted field path");
    const bool last = dot == std::string::npos;
    if (cur.IsSequence()) {
      char* end = nullptr;
      const long idx = std::strtol(key.c_str(), &end, 10);
      if (!end || *end != '\0' || idx < 0 || static_cast<std::size_t>(idx) >= cur.size())
        throw InputError(at + "field '" + done + "' is a list of " + std::to_string(cur.size()) +
                         " items; expected an index in 0.." + std::to_string(static_cast<long>(cur.size()) - 1) +
                         ", got '" + key + "'");
      if (last) {
        cur[static_cast<std::size_t>(idx)] = value;
        return;
      }
      YAML::Node next = cur[static_cast<std::size_t>(idx)];
      cur.reset(next);
    } else {
      if (!cur.IsMap() && !cur.IsNull())
        throw InputError(at + "field '" + done + "' is a value, not a mapping; cannot set '" + path + "'");
      if (last) {
        cur[key] = value;
        return;
      }
      if (!cur[key] || cur[key].IsNull()) cur[key] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[key];
      cur.reset(next);
    }
    done += (done.empty() ? "" : ".") + key;
    start = dot + 1;
  }
}

ConfigNode load_with_overrides(const std::filesystem::path& file, const Overrides& ov, const std::string& label) {
  ConfigNode root = ConfigNode::load_file(file);
  for (const auto& [k, v] : ov) apply_override(root, k, v, label);
  return root;
}

std::pair<std::string, YAML::Node> parse_setting(const std::string& setting, const std::string& label) {
  const std::size_t eq = setting.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(label + " '" + setting + "': expected FIELD=VALUE (e.g. integrator.step=0.01)");
  const std::string path = setting.substr(0, eq), text = setting.substr(eq + 1);
  if (text.empty()) throw InputError(label + " '" + setting + "': expected a value after '='");
  const ConfigNode v = ConfigNode::parse_string(text, label + " " + path);  // one YAML document, checked
  return {path, v.raw()};
}

}  // namespace fdyn
