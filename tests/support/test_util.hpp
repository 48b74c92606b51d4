#pragma once
//! Helpers shared by tests: temporary folders, writing small input files, running the CLI.
#include "fdyn/build_info.hpp"
#include "fdyn/test_paths.hpp"
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace fdyn::test {

//! Uniform numbers from a xorshift generator: the same draws on every machine and library.
struct Uniform {
  std::uint64_t state;
  //! In [a, b).
  double operator()(double a, double b) {
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    return a + (b - a) * static_cast<double>(state >> 11) / 9007199254740992.0;
  }
  //! In [-1, 1).
  double operator()() { return (*this)(-1.0, 1.0); }
};

//! A fresh temporary folder, removed when the object dies.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("fdyn_test_" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

struct CliResult {
  int exit_code = -1;
  std::string output;  //!< stdout + stderr
};

//! Runs build/fdyn with arguments (a shell command line), capturing output.
inline CliResult run_fdyn(const std::string& args, const std::filesystem::path& workdir = {}) {
  TempDir tmp;
  const auto log = tmp.path() / "log.txt";
  std::string cmd;
  if (!workdir.empty()) cmd += "cd '" + workdir.string() + "' && ";
  cmd += std::string("'") + FDYN_BINARY + "' " + args + " > '" + log.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  std::ifstream in(log);
  r.output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return r;
}

//! Path of a file in the source tree (data/, tests/fixtures/ ...).
inline std::filesystem::path source_path(const std::string& rel) { return std::filesystem::path(FDYN_SOURCE_DIR) / rel; }

}  // namespace fdyn::test
