#pragma once
//! Progress bar for long runs, on stderr: simulated time, real-time factor and ETA (or, for a
//! study, runs done, runs per second and ETA).
//! Shown only when enabled (not --quiet), stderr is a terminal, and the run has taken longer
//! than a second; redrawn at most 10 times a second. Cheap to call every step.
//!
//!   Progress p(!quiet, t_end);
//!   for (...) { ...; p.update(t); }
//!   p.finish();
#include <chrono>
#include <string>

namespace fdyn::cli {

class Progress {
 public:
  //! `t_end` [s] simulated end time; `t_start` [s] its start. Disabled when !enabled or stderr
  //! is not a terminal.
  //! What the bar counts: simulated seconds of one run, or the runs of a study.
  enum class Counts { simulated_time, runs };
  Progress(bool enabled, double t_end, double t_start = 0.0, Counts counts = Counts::simulated_time);
  ~Progress();  //!< calls finish()
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void update(double t_sim);
  //! Draws the final state (if the bar was shown) and ends the line.
  void finish();
  bool enabled() const { return enabled_; }
  bool shown() const { return shown_; }

  //! The bar text for the given state (exposed for tests): `width` columns at most.
  static std::string format(double t_sim, double t_start, double t_end, double elapsed_s, int width);
  //! The same for a study: `done` of `total` runs after `elapsed_s`.
  static std::string format_runs(double done, double total, double elapsed_s, int width);

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  Counts counts_;
  bool shown_ = false;
  bool finished_ = false;
  double t_start_, t_end_, t_last_ = 0.0;
  Clock::time_point start_, last_draw_;
  void draw(double t_sim, double elapsed);
};

}  // namespace fdyn::cli
