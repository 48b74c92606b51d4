#include "fdyn/sim/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fdyn {

namespace {
const std::initializer_list<std::string_view> kStats = {"max", "min", "mean", "final", "initial", "max_abs",
                                                        "max_abs_dev", "rms_dev", "range", "drop", "rise",
                                                        "time_of_max", "time_of_min"};
}

std::vector<MetricSpec> read_metrics(const ConfigNode& n) {
  std::vector<MetricSpec> out;
  for (const auto& it : n.items()) {
    it.expect_keys({"name", "of", "stat", "reference", "from", "to", "limit"});
    MetricSpec m;
    m.name = it["name"].string();
    m.column = it["of"].string();
    m.stat = it["stat"].choice(kStats);
    if (auto r = it.get("reference")) m.reference = r->number();
    if ((m.stat == "max_abs_dev" || m.stat == "rms_dev") && !m.reference)
      it.fail("a 'reference' value for stat " + m.stat);
    if (auto f = it.get("from")) m.from = f->number(Dim::time);
    if (auto t = it.get("to")) m.to = t->number(Dim::time);
    if (it.has("from") && it.has("to") && !(m.from < m.to)) it["to"].fail("a time after 'from' (" + std::to_string(m.from) + " s)");
    if (auto l = it.get("limit")) {
      l->expect_keys({"max", "min"});
      if (auto v = l->get("max")) m.limit_max = v->number();
      if (auto v = l->get("min")) m.limit_min = v->number();
    }
    for (const auto& o : out)
      if (o.name == m.name) it["name"].fail("a metric name not used before in this list");
    out.push_back(m);
  }
  return out;
}

void check_metric_columns(const std::vector<MetricSpec>& specs, const std::vector<Signal>& columns,
                          const ConfigNode& n) {
  const auto items = n.items();
  for (std::size_t i = 0; i < specs.size(); ++i) {
    bool ok = false;
    for (const auto& c : columns) ok = ok || c.name == specs[i].column || c.column() == specs[i].column;
    if (!ok) {
      std::string best, list;
      std::size_t bd = 99;
      for (const auto& c : columns) {
        list += (list.empty() ? "" : ", ") + c.name;
        const auto d = edit_distance(c.name, specs[i].column);
        if (d < bd) bd = d, best = c.name;
      }
      std::string hint = bd <= 3 ? " (did you mean '" + best + "'?)" : "";
      items[i]["of"].fail("the name of an output column" + hint + "; columns: " + list);
    }
  }
}

double compute_metric(const MetricSpec& m, const History& h) {
  const int c = h.find(m.column);
  if (c < 0) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> t, v;
  for (std::size_t r = 0; r < h.rows(); ++r) {
    const double tt = h.at(r, 0);
    if (tt < m.from - 1e-9 || tt > m.to + 1e-9) continue;
    t.push_back(tt);
    v.push_back(h.at(r, static_cast<std::size_t>(c)));
  }
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto [mn, mx] = std::minmax_element(v.begin(), v.end());
  const double ref = m.reference.value_or(0.0);
  if (m.stat == "max") return *mx;
  if (m.stat == "min") return *mn;
  if (m.stat == "final") return v.back();
  if (m.stat == "initial") return v.front();
  if (m.stat == "range") return *mx - *mn;
  if (m.stat == "drop") return v.front() - *mn;
  if (m.stat == "rise") return *mx - v.front();
  if (m.stat == "time_of_max") return t[static_cast<std::size_t>(mx - v.begin())];
  if (m.stat == "time_of_min") return t[static_cast<std::size_t>(mn - v.begin())];
  if (m.stat == "mean") {
    double s = 0;
    for (double a : v) s += a;
    return s / static_cast<double>(v.size());
  }
  if (m.stat == "max_abs") {
    double s = 0;
    for (double a : v) s = std::max(s, std::abs(a));
    return s;
  }
  if (m.stat == "max_abs_dev") {
    double s = 0;
    for (double a : v) s = std::max(s, std::abs(a - ref));
    return s;
  }
  if (m.stat == "rms_dev") {
    double s = 0;
    for (double a : v) s += (a - ref) * (a - ref);
    return std::sqrt(s / static_cast<double>(v.size()));
  }
  return std::numeric_limits<double>::quiet_NaN();
}

nlohmann::json compute_metrics(const std::vector<MetricSpec>& specs, const History& h) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& m : specs) {
    const double v = compute_metric(m, h);
    const int c = h.find(m.column);
    nlohmann::json e;
    e["value"] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    std::string unit = c >= 0 ? h.columns[static_cast<std::size_t>(c)].unit : "";
    if (m.stat == "time_of_max" || m.stat == "time_of_min") unit = "s";
    e["unit"] = unit;
    e["of"] = m.column;
    e["stat"] = m.stat;
    if (m.limit_max || m.limit_min) {
      bool pass = std::isfinite(v);
      if (m.limit_max) {
        e["limit_max"] = *m.limit_max;
        pass = pass && v <= *m.limit_max;
      }
      if (m.limit_min) {
        e["limit_min"] = *m.limit_min;
        pass = pass && v >= *m.limit_min;
      }
      e["pass"] = pass;
    }
    j[m.name] = e;
  }
  return j;
}

}  // namespace fdyn
