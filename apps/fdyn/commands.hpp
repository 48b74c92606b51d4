#pragma once
//! Sub-commands of the `fdyn` program. Each lives in its own cmd_*.cpp and registers itself
//! with CLI11 from main.cpp; the returned callback runs after parsing and returns the exit code.
#include <CLI/CLI.hpp>

#include <functional>
#include <memory>

namespace fdyn::cli {

//! Exit codes: 0 ok, 1 usage error, 2 bad input, 3 numerical failure, 4 I/O error, 5 metric outside its limit, 130 interrupted.
enum Exit : int { kOk = 0, kUsage = 1, kBadInput = 2, kNumerical = 3, kIoError = 4, kMetricsFailed = 5, kInterrupted = 130 };

using Action = std::function<int()>;
//! Registers a sub-command on `app`, storing its action in `action` (set when it is chosen).
using Registrar = void (*)(CLI::App& app, Action& action);

void register_run(CLI::App& app, Action& action);
void register_batch(CLI::App& app, Action& action);
void register_rotor(CLI::App& app, Action& action);
void register_results(CLI::App& app, Action& action);  //!< report, plot, index (cmd_report.cpp)
void register_trim(CLI::App& app, Action& action);    //!< trim, trim-map, linearize (cmd_trim*.cpp, cmd_linearize.cpp)

}  // namespace fdyn::cli
