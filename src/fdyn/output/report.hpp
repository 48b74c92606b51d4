#pragma once
//! The HTML report (DIR/report.html): ONE self-contained file that opens offline, with the
//! summary table, the time histories grouped as the papers group them, a 3D view of the
//! trajectory with an animated aircraft, and optional analysis sections.
//!
//! The page is the viewer template built from viewer/ (npm + esbuild, see cmake/viewer.cmake)
//! with the report data inlined as JSON. The data layout (also what `analyses` may hold) is in
//! README.md; in short:
//!   { "title", "subtitle", "generator", "vehicle": "auto"|"rotorcraft"|"fixedwing",
//!     "runs": [ {"name", "columns": [{"name","unit"}], "data": [[column 0 = t], [column 1], ...]} ],
//!     "summary": {...}, "analyses": {...} }
//! analyses (every key optional):
//!   "eigenvalues":   [ {"label": "trim B", "values": [[re, im], ...]} ]   (s-plane, mode table)
//!   "eigen_vs_time": {"t": [...], "real": [[series 1], [series 2], ...], "labels": [...]}
//!   "hurwitz":       {"t": [...], "series": {"Y_C": [...], "sigma_na": [...]}, "thresholds": {"Y_C": 1}}
//!   "corridor":      {"V": [...], "V_unit": "km/h", "delta_min": [...], "delta_max": [...]}
//!   "plots":         [ {"title", "x_label", "y_label", "x": [...], "series": {"name": [...]}} ]
//!   "trim":          {"title": "...", "values": {"alpha": {"value": 6.28, "unit": "deg"}, ...}}
//!   "tables":        [ {"title", "columns": [...], "rows": [[...], ...]} ]
//! Each of eigen_vs_time, hurwitz, corridor, plots, trim, tables may also be a list of such objects.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fdyn/output/output.hpp"
#include "fdyn/io/history.hpp"

namespace fdyn {

struct ReportOptions {
  std::string title;                    //!< page title (default "fdyn report")
  std::string subtitle;                 //!< e.g. the scenario file and vehicle
  std::string vehicle = "auto";         //!< 3D model: "rotorcraft", "fixedwing" or "auto" (from the columns)
  std::size_t max_points = 4000;        //!< per run; longer histories are thinned uniformly (first and last row kept)
  nlohmann::json analyses = nlohmann::json::object();  //!< optional analysis sections (see above)
  std::filesystem::path template_file;  //!< empty: report_template_path()
  std::string file_name = "report.html";
};

//! One named history of a study (several runs in one report, overlaid in the plots).
struct ReportRun {
  std::string name;
  const History* history = nullptr;
};

//! A single run: writes opt.file_name (report.html) through `out`.
void write_report(OutputDir& out, const History& h, const nlohmann::json& summary, const ReportOptions& opt);
//! A study: several named histories and the study's analyses (opt.analyses).
void write_study_report(OutputDir& out, const std::vector<ReportRun>& runs, const nlohmann::json& summary,
                        const ReportOptions& opt);

//! The page itself (what write_* writes).
std::string render_report_html(const std::vector<ReportRun>& runs, const nlohmann::json& summary,
                               const ReportOptions& opt);
//! The report data as JSON text, ready to inline in the template (every '<' escaped as \u003c).
std::string report_data_json(const std::vector<ReportRun>& runs, const nlohmann::json& summary,
                             const ReportOptions& opt);

//! Where the viewer template is: $FDYN_REPORT_TEMPLATE, else the path compiled in by
//! cmake/viewer.cmake, else viewer/report_template.html next to the running program, else
//! viewer/dist/report_template.html in the source tree. Throws std::runtime_error (saying how to
//! build it) when none exists.
std::filesystem::path report_template_path();

}  // namespace fdyn
