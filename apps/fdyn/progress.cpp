#include "progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fdyn::cli {

namespace {
constexpr double kShowAfter = 1.0;      //!< [s] real time before the bar appears
constexpr double kRedrawPeriod = 0.1;   //!< [s] at most 10 redraws a second
constexpr int kDefaultWidth = 80;

int terminal_width() {
  winsize ws{};
  if (ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 20) return ws.ws_col;
  return kDefaultWidth;
}

std::string duration(double s) {
  char buf[32];
  if (!std::isfinite(s) || s < 0) return "--";
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s) / 3600, (static_cast<int>(s) % 3600) / 60);
  return buf;
}

// "[####....]" + tail, the bar as wide as fits in `width` columns (at most 40, none below 5).
std::string with_bar(const std::string& tail, int tail_cols, double frac, int width) {
  const int bar = std::max(0, std::min(40, width - tail_cols - 3));
  if (bar < 5) return tail;
  const int fill = static_cast<int>(std::lround(frac * bar));
  return "[" + std::string(static_cast<std::size_t>(fill), '#') + std::string(static_cast<std::size_t>(bar - fill), '.') + "]" +
         tail;
}
}  // namespace

Progress::Progress(bool enabled, double t_end, double t_start, Counts counts)
    : enabled_(enabled && isatty(STDERR_FILENO) && t_end > t_start),
      counts_(counts),
      t_start_(t_start),
      t_end_(t_end),
      start_(Clock::now()),
      last_draw_(start_) {}

Progress::~Progress() { finish(); }

std::string Progress::format(double t_sim, double t_start, double t_end, double elapsed, int width) {
  const double span = t_end - t_start;
  const double frac = span > 0 ? std::clamp((t_sim - t_start) / span, 0.0, 1.0) : 1.0;
  const double done = t_sim - t_start;
  const double rtf = elapsed > 0 ? done / elapsed : 0.0;  // simulated seconds per real second
  const double eta = rtf > 0 ? (t_end - t_sim) / rtf : NAN;
  char tail[128];
  std::snprintf(tail, sizeof tail, " %3.0f%%  t = %.1f/%.1f s  %.3g× real time  ETA %s", 100.0 * frac, t_sim, t_end,
                rtf, duration(frac >= 1.0 ? 0.0 : eta).c_str());
  // the multiplication sign is 2 bytes but 1 column
  return with_bar(tail, static_cast<int>(std::string(tail).size()) - 1, frac, width);
}

std::string Progress::format_runs(double done, double total, double elapsed, int width) {
  const double frac = total > 0 ? std::clamp(done / total, 0.0, 1.0) : 1.0;
  const double rate = elapsed > 0 ? done / elapsed : 0.0;  // runs per real second
  const double eta = rate > 0 ? (total - done) / rate : NAN;
  char tail[128];
  std::snprintf(tail, sizeof tail, " %3.0f%%  %.0f/%.0f runs  %.3g runs/s  ETA %s", 100.0 * frac, done, total, rate,
                duration(frac >= 1.0 ? 0.0 : eta).c_str());
  return with_bar(tail, static_cast<int>(std::string(tail).size()), frac, width);
}

void Progress::draw(double t_sim, double elapsed) {
  const std::string line = counts_ == Counts::runs ? format_runs(t_sim, t_end_, elapsed, terminal_width() - 1)
                                                   : format(t_sim, t_start_, t_end_, elapsed, terminal_width() - 1);
  std::fprintf(stderr, "\r%s\x1b[K", line.c_str());
  std::fflush(stderr);
  shown_ = true;
}

void Progress::update(double t_sim) {
  if (!enabled_ || finished_) return;
  t_last_ = t_sim;
  const auto now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < kShowAfter) return;
  if (shown_ && std::chrono::duration<double>(now - last_draw_).count() < kRedrawPeriod) return;
  last_draw_ = now;
  draw(t_sim, elapsed);
}

void Progress::finish() {
  if (finished_) return;
  finished_ = true;
  if (!shown_) return;
  draw(t_last_, std::chrono::duration<double>(Clock::now() - start_).count());
  std::fputc('\n', stderr);
}

}  // namespace fdyn::cli
