#include "fdyn/output/kml.hpp"

#include <cstdio>
#include <stdexcept>

#include "fdyn/output/geodesy.hpp"
#include "fdyn/output/markup.hpp"
#include "fdyn/output/number_format.hpp"

namespace fdyn {


void write_kml(std::ostream& os, const std::vector<KmlTrack>& tracks, const KmlOptions& opt) {
  const IsoTimeBase when(opt.reference_time);  // validates the format
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<kml xmlns=\"http://www.opengis.net/kml/2.2\" xmlns:gx=\"http://www.google.com/kml/ext/2.2\">\n"
        "<Document>\n<name>"
     << xml_escape(opt.title) << "</name>\n";
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const KmlTrack& k = tracks[i];
    if (!k.history) throw std::invalid_argument("write_kml: track without history");
    const auto samples = geo_track(*k.history, opt.origin);
    os << "<Style id=\"s" << i << "\"><LineStyle><color>" << xml_escape(k.color)
       << "</color><width>3</width></LineStyle><IconStyle><color>" << xml_escape(k.color)
       << "</color></IconStyle></Style>\n";
    os << "<Style id=\"g" << i << "\"><LineStyle><color>80808080</color><width>2</width></LineStyle></Style>\n";
    os << "<Placemark>\n<name>" << xml_escape(k.name) << "</name>\n<styleUrl>#s" << i << "</styleUrl>\n";
    os << "<gx:Track>\n<altitudeMode>absolute</altitudeMode>\n";
    std::string text;
    for (const auto& s : samples) {
      text = "<when>";
      text += when.plus(s.t);
      text += "</when>\n";
      os << text;
    }
    for (const auto& s : samples) {  // (exactly "<gx:coord>%.8f %.8f %.2f</gx:coord>\n")
      text = "<gx:coord>";
      append_fixed(text, s.p.longitude_deg, 8);
      text += ' ';
      append_fixed(text, s.p.latitude_deg, 8);
      text += ' ';
      append_fixed(text, s.p.altitude_m, 2);
      text += "</gx:coord>\n";
      os << text;
    }
    os << "</gx:Track>\n</Placemark>\n";
    os << "<Placemark>\n<name>" << xml_escape(k.name) << " (ground track)</name>\n<styleUrl>#g" << i
       << "</styleUrl>\n<LineString>\n<tessellate>1</tessellate>\n<altitudeMode>clampToGround</altitudeMode>\n"
          "<coordinates>\n";
    for (const auto& s : samples) {  // (exactly "%.8f,%.8f,0\n")
      text.clear();
      append_fixed(text, s.p.longitude_deg, 8);
      text += ',';
      append_fixed(text, s.p.latitude_deg, 8);
      text += ",0\n";
      os << text;
    }
    os << "</coordinates>\n</LineString>\n</Placemark>\n";
  }
  os << "</Document>\n</kml>\n";
}

void write_kml(std::ostream& os, const History& h, const std::string& name, const KmlOptions& opt) {
  write_kml(os, std::vector<KmlTrack>{KmlTrack{name, &h, "ffbf5f1f"}}, opt);
}

}  // namespace fdyn
