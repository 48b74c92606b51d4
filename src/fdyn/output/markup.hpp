#pragma once
//! Text helpers for the XML/HTML files fdyn writes (KML, out/index.html, reports).
#include <string>

namespace fdyn {

//! Escapes &, <, > and " for XML/HTML text and attribute values (KML, HTML).
std::string xml_escape(const std::string& s);

}  // namespace fdyn
