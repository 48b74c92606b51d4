#pragma once
//! Scalar metrics of a run, computed from its history, as declared in a scenario:
//!   metrics:
//!     - {name: peak_alpha, of: alpha, stat: max}
//!     - {name: height_error, of: y_g, stat: max_abs_dev, reference: 100, from: 20, to: 60}
//!     - {name: speed_loss, of: V, stat: drop}         # first value - minimum
//! stat: max, min, mean, final, initial, max_abs, max_abs_dev (needs reference), rms_dev
//! (needs reference), range (max - min), drop (initial - min), rise (max - initial),
//! time_of_max, time_of_min. `from`/`to` [s] restrict the time window. Optional
//! `limit: {max: X}` / `{min: X}` marks the metric pass/fail in the summary.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fdyn/io/config.hpp"
#include "fdyn/io/history.hpp"

namespace fdyn {

struct MetricSpec {
  std::string name;
  std::string column;
  std::string stat;
  std::optional<double> reference;  //!< in the column's display unit
  double from = -1e300, to = 1e300;  //!< [s]
  std::optional<double> limit_max, limit_min;
};

std::vector<MetricSpec> read_metrics(const ConfigNode& n);
//! Checks that every metric names an existing column (error names the file/field).
void check_metric_columns(const std::vector<MetricSpec>& m, const std::vector<Signal>& columns, const ConfigNode& n);
//! {name: {value, unit, of, stat, [limit, pass]}}
nlohmann::json compute_metrics(const std::vector<MetricSpec>& specs, const History& h);
double compute_metric(const MetricSpec& m, const History& h);

}  // namespace fdyn
