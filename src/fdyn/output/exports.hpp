#pragma once
//! The trajectory files of a run or study folder: trajectory.acmi (Tacview) and trajectory.kml
//! (Google Earth), one object/track per named history.
#include <string>
#include <vector>

#include "fdyn/io/geo.hpp"
#include "fdyn/output/output.hpp"
#include "fdyn/output/report.hpp"

namespace fdyn {

struct TrajectoryExportOptions {
  GeoOrigin origin;                                     //!< the scenario's geographic origin
  std::string reference_time = "2023-06-01T09:00:00Z";  //!< ISO 8601 UTC of t = 0
  std::string title = "fdyn run";
  std::string acmi_model = "Air+FixedWing";             //!< Tacview object type (the vehicle kit's acmi_model)
};

//! Writes trajectory.acmi and trajectory.kml through `out`. Histories without position columns
//! (x_g and y_g or H) are skipped; returns how many were written (0: no file written).
int write_trajectory_exports(OutputDir& out, const std::vector<ReportRun>& runs, const TrajectoryExportOptions& opt);

}  // namespace fdyn
