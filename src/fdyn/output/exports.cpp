#include "fdyn/output/exports.hpp"

#include "fdyn/output/acmi.hpp"
#include "fdyn/output/kml.hpp"

namespace fdyn {

namespace {
// Tacview colour names and the same colours for KML (aabbggrr).
constexpr const char* kAcmiColors[] = {"Blue", "Red", "Green", "Orange", "Violet", "Cyan", "Yellow", "Grey"};
constexpr const char* kKmlColors[] = {"ffbf5f1f", "ff5b49d1", "ff4b9d2a", "ff008ae0",
                                      "ffb53f7b", "ffa3a300", "ff00d7ff", "ff808080"};
constexpr std::size_t kNColors = sizeof(kAcmiColors) / sizeof(kAcmiColors[0]);
}  // namespace

int write_trajectory_exports(OutputDir& out, const std::vector<ReportRun>& runs, const TrajectoryExportOptions& opt) {
  std::vector<AcmiObject> objects;
  std::vector<KmlTrack> tracks;
  const std::string& type = opt.acmi_model;
  for (const auto& r : runs) {
    if (!r.history || r.history->find("x_g") < 0 || (r.history->find("y_g") < 0 && r.history->find("H") < 0))
      continue;
    const std::size_t k = objects.size() % kNColors;
    objects.push_back(AcmiObject{r.name, r.history, type, kAcmiColors[k]});
    tracks.push_back(KmlTrack{r.name, r.history, kKmlColors[k]});
  }
  if (objects.empty()) return 0;
  AcmiOptions ao;
  ao.origin = opt.origin;
  ao.reference_time = opt.reference_time;
  ao.title = opt.title;
  KmlOptions ko;
  ko.origin = opt.origin;
  ko.reference_time = opt.reference_time;
  ko.title = opt.title;
  out.write("trajectory.acmi", [&](std::ostream& os) { write_acmi(os, objects, ao); });
  out.write("trajectory.kml", [&](std::ostream& os) { write_kml(os, tracks, ko); });
  return static_cast<int>(objects.size());
}

}  // namespace fdyn
