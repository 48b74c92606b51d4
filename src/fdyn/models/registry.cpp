//! Vehicle types by their `type:` field and study types by their `study:` field: one line each.
//! A new vehicle type is one folder under models/ with its kit function, and one line here.
#include "fdyn/models/registry.hpp"

#include "fdyn/io/errors.hpp"
#include "fdyn/sim/montecarlo.hpp"

namespace fdyn {

namespace {
// `study: montecarlo` (sim/montecarlo.hpp), flying the shipped models.
nlohmann::json montecarlo_study(const ConfigNode& root, OutputDir& out, const StudyContext& ctx) {
  return montecarlo::run_study(root, out, ctx, model_registry());
}
}  // namespace

const ModelRegistry& model_registry() {
  static const ModelRegistry registry(
      {
          rigid_body_kit(),
          high_alpha_kit(),
          tiltrotor_kit(),
      },
      {
          high_alpha_study_type(),
          {"montecarlo", "one scenario flown N times with dispersed fields (docs/montecarlo.md)", &montecarlo_study},
      });
  return registry;
}

const TrimSpecification& trim_specification(const Vehicle& v) { return model_registry().trim_specification(v); }

}  // namespace fdyn
