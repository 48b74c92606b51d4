#pragma once
//! Studies: analyses that are more than one simulation (the high-alpha paper's set of runs,
//! linearizations along them, trim maps ...). A study file has a top-level `study:` field naming
//! its type; `fdyn run STUDY_FILE --out DIR` dispatches here.
#include <atomic>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "fdyn/io/config.hpp"
#include "fdyn/output/output.hpp"

namespace fdyn {

struct StudyContext {
  bool quiet = false;
  //! Set (by SIGINT/SIGTERM) -> the study stops its runs early; the caller then writes nothing.
  const std::atomic<bool>* cancel = nullptr;
  bool cancelled() const { return cancel && cancel->load(); }
};

//! Runs the study described by `root`, writing its files through `out` (not committed by the
//! study: the caller commits on success). Returns the study's summary (written as summary.json).
using StudyRunner = nlohmann::json (*)(const ConfigNode& root, OutputDir& out, const StudyContext& ctx);

struct StudyType {
  const char* name;
  const char* description;
  StudyRunner run;
};
//! Study types are registered in the model registry (sim/model_registry.hpp).

}  // namespace fdyn
