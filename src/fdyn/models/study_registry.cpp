//! Study types by their `study:` field. Add a line here for a new study type.
#include "fdyn/sim/study.hpp"
#include "fdyn/models/high_alpha/high_alpha_study.hpp"
#include "fdyn/sim/montecarlo.hpp"

namespace fdyn {

const std::vector<StudyType>& study_types() {
  static const std::vector<StudyType> types = {
      {"high_alpha", "paper 001: high-alpha trim, Cobra, perturbed runs, eigenvalues along them, reduced model", &high_alpha::run_study},
      {"montecarlo", "one scenario flown N times with dispersed fields (sim/montecarlo.hpp)", &montecarlo::run_study},
  };
  return types;
}

}  // namespace fdyn
