#pragma once
//! KML export for Google Earth (DIR/trajectory.kml): per run a Placemark with a gx:Track (one
//! <when> per output time, then one <gx:coord>lon lat alt</gx:coord> per time, altitude
//! absolute [m] MSL) and a Placemark with the ground track (LineString clamped to the ground).
#include <ostream>
#include <string>
#include <vector>

#include "fdyn/io/geo.hpp"
#include "fdyn/io/history.hpp"

namespace fdyn {

struct KmlOptions {
  GeoOrigin origin;
  std::string reference_time = "2023-06-01T09:00:00Z";  //!< ISO 8601 UTC of t = 0
  std::string title = "fdyn run";
};

struct KmlTrack {
  std::string name = "fdyn";
  const History* history = nullptr;  //!< needs t, x_g, y_g (or H); z_g optional
  std::string color = "ffbf5f1f";     //!< KML colour aabbggrr
};

void write_kml(std::ostream& os, const std::vector<KmlTrack>& tracks, const KmlOptions& opt);
void write_kml(std::ostream& os, const History& h, const std::string& name, const KmlOptions& opt);

}  // namespace fdyn
