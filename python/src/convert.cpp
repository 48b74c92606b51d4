//! Python values to fdyn inputs (YAML nodes, overrides at dotted paths) and the shared helpers.
#include "bindings.hpp"

namespace fdyn::py_binding {

YAML::Node to_yaml(const py::handle& v, const std::string& where) {
  if (v.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(v)) return YAML::Node(v.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(v)) return YAML::Node(std::to_string(v.cast<long long>()));
  const bool container = py::isinstance<py::str>(v) || py::isinstance<py::dict>(v) || py::isinstance<py::list>(v) ||
                         py::isinstance<py::tuple>(v) || py::isinstance<py::array>(v);
  if (py::isinstance<py::float_>(v) || (!container && py::hasattr(v, "__float__"))) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v.cast<double>());
    return YAML::Node(std::string(buf));
  }
  if (py::isinstance<py::str>(v)) return YAML::Node(v.cast<std::string>());
  if (py::isinstance<py::dict>(v)) {
    YAML::Node m(YAML::NodeType::Map);
    for (auto [k, val] : v.cast<py::dict>()) m[py::str(k).cast<std::string>()] = to_yaml(val, where);
    return m;
  }
  if (py::isinstance<py::array>(v)) return to_yaml(v.attr("tolist")(), where);
  if (py::isinstance<py::sequence>(v)) {
    YAML::Node s(YAML::NodeType::Sequence);
    for (auto item : v.cast<py::sequence>()) s.push_back(to_yaml(item, where));
    return s;
  }
  throw InputError("overrides: field '" + where + "': expected a number, string, bool, list or dict, got " +
                   py::str(py::type::of(v)).cast<std::string>());
}

Overrides read_overrides(const py::object& o) {
  Overrides out;
  if (o.is_none()) return out;
  if (!py::isinstance<py::dict>(o)) throw InputError("overrides: expected a dict {\"field.path\": value}");
  for (auto [k, v] : o.cast<py::dict>()) {
    const std::string key = py::str(k).cast<std::string>();
    out.emplace_back(key, to_yaml(v, key));
  }
  return out;
}

Scenario load_scenario_file(const std::filesystem::path& file, const Overrides& ov) {
  const ConfigNode root = load_with_overrides(file, ov);
  if (root.has("study"))
    throw InputError(file.string() + ": a study file ('" + root["study"].string() +
                     "'); fdyn.run runs scenario files, run studies with the command line (fdyn run)");
  return load_scenario(root, model_registry());
}

py::list signals(const std::vector<Signal>& s) {
  py::list l;
  for (const auto& x : s) l.append(py::make_tuple(x.name, x.unit, x.description));
  return l;
}

py::tuple error_of(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const InputError& x) {
    return py::make_tuple("input", x.what());
  } catch (const NumericalError& x) {
    return py::make_tuple("numerical", x.what());
  } catch (const std::exception& x) {
    return py::make_tuple("error", x.what());
  }
}

unsigned thread_count(int threads, std::size_t jobs) {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const unsigned n = threads > 0 ? static_cast<unsigned>(threads) : hw;
  return static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(n, jobs)));
}

}  // namespace fdyn::py_binding
