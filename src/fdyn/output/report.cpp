#include "fdyn/build_info.hpp"
#include "fdyn/output/report.hpp"
#include "fdyn/output/number_format.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace fdyn {

namespace fs = std::filesystem;

namespace {

constexpr const char* kDataMarker = "__FDYN_REPORT_DATA__";
constexpr const char* kTemplateName = "report_template.html";

void append_json_string(std::string& out, const std::string& s) { out += nlohmann::json(s).dump(); }

void append_run(std::string& out, const ReportRun& r, std::size_t max_points) {
  const History& h = *r.history;
  const std::size_t n = h.rows();
  const std::size_t stride = (max_points > 1 && n > max_points) ? (n + max_points - 2) / (max_points - 1) : 1;
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < n; i += stride) rows.push_back(i);
  if (n && rows.back() != n - 1) rows.push_back(n - 1);

  out += "{\"name\":";
  append_json_string(out, r.name);
  out += ",\"columns\":[";
  for (std::size_t c = 0; c < h.cols(); ++c) {
    if (c) out += ',';
    out += "{\"name\":";
    append_json_string(out, h.columns[c].name);
    out += ",\"unit\":";
    append_json_string(out, h.columns[c].unit);
    out += '}';
  }
  out += "],\"data\":[";
  for (std::size_t c = 0; c < h.cols(); ++c) {
    if (c) out += ',';
    out += '[';
    // The column's numbers, 7 significant digits (the plots need no more; keeps the page small), NaN
    // and infinities as null, written straight into the page text (room for the longest, then trimmed).
    const std::size_t at = out.size();
    out.resize(at + rows.size() * (kNumberBufferSize + 1));
    char* const start = out.data() + at;
    char* p = start;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      if (k) *p++ = ',';
      const double v = h.at(rows[k], c);
      if (std::isfinite(v)) {
        p = format_general(p, v, 7);  // exactly printf's "%.7g" (C locale)
      } else {
        std::memcpy(p, "null", 4);
        p += 4;
      }
    }
    out.resize(at + static_cast<std::size_t>(p - start));
    out += ']';
  }
  out += "],\"rows\":" + std::to_string(n) + ",\"stride\":" + std::to_string(stride) + "}";
}

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  return buf;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::error_code ec;
  const auto size = fs::file_size(p, ec);
  if (!in || ec) throw std::runtime_error("cannot read the report template " + p.string());
  std::string text(static_cast<std::size_t>(size), '\0');  // read in one piece (the page is large)
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.gcount() != static_cast<std::streamsize>(text.size()))
    throw std::runtime_error("cannot read the report template " + p.string());
  return text;
}

fs::path exe_dir() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : p.parent_path();
}

}  // namespace

fs::path report_template_path() {
  std::vector<fs::path> tried;
  if (const char* env = std::getenv("FDYN_REPORT_TEMPLATE"); env && *env) tried.emplace_back(env);
#ifdef FDYN_REPORT_TEMPLATE_FILE
  tried.emplace_back(FDYN_REPORT_TEMPLATE_FILE);
#endif
  if (const fs::path d = exe_dir(); !d.empty()) {
    tried.push_back(d / "viewer" / kTemplateName);
    tried.push_back(d / ".." / "share" / "fdyn" / kTemplateName);
  }
#ifdef FDYN_SOURCE_DIR
  tried.push_back(fs::path(FDYN_SOURCE_DIR) / "viewer" / "dist" / kTemplateName);
#endif
  std::error_code ec;
  for (const auto& p : tried)
    if (fs::is_regular_file(p, ec)) return p;
  std::string list;
  for (const auto& p : tried) list += "\n  " + p.string();
  throw std::runtime_error(
      "the HTML report template was not found (build the viewer: it needs node and npm, see README.md; "
      "or set FDYN_REPORT_TEMPLATE). Looked for:" + list);
}

std::string report_data_json(const std::vector<ReportRun>& runs, const nlohmann::json& summary,
                             const ReportOptions& opt) {
  // Room for every number at its longest (the numbers are written into the string in place:
  // without it, the string would copy itself each time it outgrew its capacity).
  std::size_t room = 4096;
  for (const auto& r : runs)
    if (r.history) {
      const std::size_t n = r.history->rows(), cap = opt.max_points > 1 ? std::min(n, opt.max_points + 1) : n;
      room += (cap + 1) * r.history->cols() * (kNumberBufferSize + 1) + 64 * r.history->cols();
    }
  std::string out;
  out.reserve(room);
  out = "{\"title\":";
  append_json_string(out, opt.title.empty() ? std::string("fdyn report") : opt.title);
  out += ",\"subtitle\":";
  append_json_string(out, opt.subtitle);
  out += ",\"generator\":";
  append_json_string(out, std::string("fdyn ") + FDYN_VERSION);
  out += ",\"created\":";
  append_json_string(out, now_utc());
  out += ",\"vehicle\":";
  append_json_string(out, opt.vehicle);
  out += ",\"runs\":[";
  bool first = true;
  for (const auto& r : runs) {
    if (!r.history) throw std::invalid_argument("report run '" + r.name + "' has no history");
    if (r.history->cols() == 0 || r.history->columns[0].name != "t")
      throw std::invalid_argument("report run '" + r.name + "': column 0 of a history must be t");
    if (!first) out += ',';
    first = false;
    append_run(out, r, opt.max_points);
  }
  out += "],\"summary\":";
  out += (summary.is_null() ? nlohmann::json::object() : summary).dump();  // NaN/Inf -> null
  out += ",\"analyses\":";
  out += (opt.analyses.is_null() ? nlohmann::json::object() : opt.analyses).dump();
  out += '}';
  // Inside <script type="application/json"> the text must not contain "</script" or "<!--":
  // '<' occurs only inside JSON strings here, where \u003c is the same character.
  if (out.find('<') == std::string::npos) return out;
  std::string safe;
  safe.reserve(out.size() + 64);
  std::size_t from = 0;
  for (std::size_t lt = out.find('<'); lt != std::string::npos; from = lt + 1, lt = out.find('<', from)) {
    safe.append(out, from, lt - from);
    safe += "\\u003c";
  }
  safe.append(out, from, std::string::npos);
  return safe;
}

namespace {
//! The page as three pieces: the template before its data marker, the data, the template after it.
struct PagePieces {
  std::string html;        //!< the template
  std::size_t marker = 0;  //!< where its data marker starts
  std::string data;
  std::string_view head() const { return std::string_view(html).substr(0, marker); }
  std::string_view tail() const { return std::string_view(html).substr(marker + std::char_traits<char>::length(kDataMarker)); }
};
PagePieces page_pieces(const std::vector<ReportRun>& runs, const nlohmann::json& summary, const ReportOptions& opt) {
  const fs::path tpl = opt.template_file.empty() ? report_template_path() : opt.template_file;
  PagePieces p{read_file(tpl), 0, {}};
  p.marker = p.html.find(kDataMarker);
  if (p.marker == std::string::npos)
    throw std::runtime_error("the report template " + tpl.string() + " has no data marker (rebuild the viewer)");
  p.data = report_data_json(runs, summary, opt);
  return p;
}
}  // namespace

std::string render_report_html(const std::vector<ReportRun>& runs, const nlohmann::json& summary,
                               const ReportOptions& opt) {
  const PagePieces p = page_pieces(runs, summary, opt);
  std::string html;
  html.reserve(p.head().size() + p.data.size() + p.tail().size());
  html.append(p.head()).append(p.data).append(p.tail());
  return html;
}

void write_study_report(OutputDir& out, const std::vector<ReportRun>& runs, const nlohmann::json& summary,
                        const ReportOptions& opt) {
  // The same text as render_report_html, straight to the file (no copy of the whole page first).
  const PagePieces p = page_pieces(runs, summary, opt);
  out.write(opt.file_name, [&](std::ostream& os) {
    for (const std::string_view piece : {p.head(), std::string_view(p.data), p.tail()})
      os.write(piece.data(), static_cast<std::streamsize>(piece.size()));
  });
}

void write_report(OutputDir& out, const History& h, const nlohmann::json& summary, const ReportOptions& opt) {
  write_study_report(out, {ReportRun{opt.title.empty() ? std::string("run") : opt.title, &h}}, summary, opt);
}

}  // namespace fdyn
