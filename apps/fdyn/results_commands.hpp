#pragma once
#include <string>
//! The result sub-commands (report, plot, index), registered together by register_results().
#include "commands.hpp"

namespace fdyn::cli {
void register_report(CLI::App& app, Action& action);  //!< cmd_report.cpp
void register_plot(CLI::App& app, Action& action);    //!< cmd_plot.cpp
void register_index(CLI::App& app, Action& action);   //!< cmd_index.cpp
//! Writes DIR/report.html for a committed run or study folder (as `fdyn report DIR`, silently).
void write_folder_report(const std::string& dir, const std::string& title);

}  // namespace fdyn::cli
