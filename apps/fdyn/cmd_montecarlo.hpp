#pragma once
//! `fdyn montecarlo` (cmd_montecarlo.cpp) and the figure drawing it shares with `fdyn plot`.
#include <string>

#include "commands.hpp"

namespace fdyn::cli {
//! Registers `fdyn montecarlo` (threads, or MPI ranks under mpirun).
void register_montecarlo(CLI::App& app, Action& action);
//! `fdyn plot DIR` (figures into DIR/figures; cmd_plot.cpp); returns its exit code.
int plot_folder(const std::string& dir);
}  // namespace fdyn::cli
