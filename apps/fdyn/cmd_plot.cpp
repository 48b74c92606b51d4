//! `fdyn plot DIR`: paper-style figures (PNG and SVG) of a run or study output folder, drawn by
//! tools/plot/fdyn_plot.py with the system Python and matplotlib (Debian python3-matplotlib).
#include "fdyn/build_info.hpp"
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "fdyn/io/errors.hpp"
#include "cmd_montecarlo.hpp"
#include "results_commands.hpp"
#include "run_output.hpp"

namespace fdyn::cli {

namespace fs = std::filesystem;

namespace {

struct Options {
  std::string dir;
  std::string out;
  std::string formats = "png,svg";
  std::string python = "/usr/bin/python3";
};

fs::path script_path() {
  if (const char* env = std::getenv("FDYN_PLOT_SCRIPT"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (const fs::path& p : {exe.parent_path() / ".." / "share" / "fdyn" / "fdyn_plot.py",
                              exe.parent_path() / ".." / "tools" / "plot" / "fdyn_plot.py"})
      if (fs::is_regular_file(p)) return p;
  }
  return fs::path(FDYN_SOURCE_DIR) / "tools" / "plot" / "fdyn_plot.py";
}

int run(const Options& o) {
  if (!fs::is_directory(o.dir)) throw InputError(o.dir + ": not a folder (expected a run or study output folder)");
  const fs::path script = script_path();
  if (!fs::is_regular_file(script)) throw std::runtime_error("plot script not found: " + script.string());
  std::vector<std::string> args = {o.python, script.string(), o.dir, "--formats", o.formats};
  if (!o.out.empty()) {
    args.push_back("--out");
    args.push_back(o.out);
  }
  // A failed or interrupted plot leaves no figures folder it created.
  const fs::path fig_dir = o.out.empty() ? fs::path(o.dir) / "figures" : fs::path(o.out);
  std::error_code ec;
  const bool fig_existed = fs::exists(fig_dir, ec);
  auto cleanup = [&] {
    std::error_code e2;
    if (!fig_existed) fs::remove_all(fig_dir, e2);
  };
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::cout.flush();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start " + o.python);
  if (pid == 0) {
    execv(argv[0], argv.data());
    std::perror(("fdyn plot: cannot run " + o.python).c_str());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error("waitpid failed");
  }
  if (interrupted() || !WIFEXITED(status) || WEXITSTATUS(status) != 0) cleanup();
  if (interrupted()) return kInterrupted;
  if (WIFEXITED(status)) {
    const int rc = WEXITSTATUS(status);
    if (rc == 127) throw std::runtime_error(o.python + " not found (install python3-matplotlib: scripts/deps.sh)");
    return rc == 0 ? kOk : rc == 2 ? kBadInput : kIoError;
  }
  return kInterrupted;
}

}  // namespace

int plot_folder(const std::string& dir) {
  Options o;
  o.dir = dir;
  return run(o);
}

void register_plot(CLI::App& app, Action& action) {
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("plot", "Paper-style figures (PNG, SVG) of a run or study output folder");
  cmd->footer(
      "Draws the figures of paper 000 (Figs. 9, 11, 13, 14, 16, 17: speed, height, nacelle angle, pitch;\n"
      "3D trajectory with ground track; conversion boundaries marked) and paper 001 (Figs. 5-16: alpha, V,\n"
      "omega_z, theta, x, H, nx, ny; eigenvalue real parts; Hurwitz indicators) from the folder's CSV files,\n"
      "plotting what exists. Figures go to DIR/figures/ unless --out is given.\n\n"
      "Examples:\n"
      "  fdyn plot out/conversion\n"
      "  fdyn plot out/high_alpha --formats png --out /tmp/figs");
  cmd->add_option("DIR", opt->dir, "run or study output folder")->required();
  cmd->add_option("--out", opt->out, "folder for the figures (default DIR/figures)")->check(kNonEmptyPath);
  cmd->add_option("--formats", opt->formats, "comma-separated: png, svg, pdf")->capture_default_str();
  cmd->add_option("--python", opt->python, "Python interpreter with matplotlib")->capture_default_str();
  cmd->callback([opt, &action] { action = [opt] { return run(*opt); }; });
}

}  // namespace fdyn::cli
