//! The model kit of vehicle type `high_alpha_longitudinal` and the `high_alpha` study type
//! (models/registry.cpp lists them).
#include "fdyn/models/high_alpha/high_alpha.hpp"
#include "fdyn/models/high_alpha/high_alpha_study.hpp"
#include "fdyn/models/high_alpha/high_alpha_trim.hpp"
#include "fdyn/models/registry.hpp"

namespace fdyn {

ModelKit high_alpha_kit() {
  ModelKit k{"high_alpha_longitudinal",
             "longitudinal fighter at high angle of attack with Goman-Khrabrov separated flow (paper 001)",
             &load_high_alpha_vehicle};
  k.acmi_model = "Air+FixedWing";
  static const HighAlphaTrim trim;  // stateless, shared by all threads
  k.trim = &trim;
  return k;
}

StudyType high_alpha_study_type() {
  return {"high_alpha", "paper 001: high-alpha trim, Cobra, perturbed runs, eigenvalues along them, reduced model",
          &high_alpha::run_study};
}

}  // namespace fdyn
