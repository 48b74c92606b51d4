#pragma once
//! DAVE-ML (AIAA S-119, "Flight Dynamic Model Exchange using XML") models: a reader built on
//! pugixml and an evaluator.
//!
//! Supported: variableDef (constants via initialValue, inputs, MathML-content calculations:
//! apply with plus, minus, times, divide, power, abs, sqrt, exp, ln, log, sin, cos, tan,
//! arcsin, arccos, arctan, min, max, floor, ceiling, lt, leq, gt, geq, eq, neq, and, or, not,
//! piecewise/piece/otherwise, ci, cn, pi), breakpointDef, griddedTableDef (top level or inside
//! a function), function (independentVarRef with min/max clamping, dependentVarRef,
//! functionDefn with griddedTableDef or griddedTableRef; n-dimensional multilinear
//! interpolation), and checkData staticShot cases (checkInputs, checkOutputs with tol).
//! Values are in the file's own units (the model's business); the caller converts.
//!
//! A model is immutable after loading; evaluate() takes the inputs and returns every variable,
//! so one model serves many threads.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fdyn {

class DavemlModel {
 public:
  //! Loads and checks a DAVE-ML file. Throws InputError "file:line: element <name>: ...".
  static DavemlModel load(const std::filesystem::path& file);
  static DavemlModel parse(const std::string& text, const std::string& file_name);

  struct Variable {
    std::string id, name, units;
    double initial = 0.0;
    double min = -1e300, max = 1e300;  //!< minValue/maxValue: inputs are clamped to them
    bool has_initial = false, is_input = false, is_output = false;
    int calculation = -1;  //!< index of its expression, -1 none
    int function = -1;     //!< index of the function that defines it, -1 none
  };
  struct CheckSignal {
    int var = -1;
    double value = 0.0, tol = 0.0;
  };
  struct CheckCase {
    std::string name;
    std::vector<CheckSignal> inputs, outputs;
  };

  const std::vector<Variable>& variables() const { return vars_; }
  int find(const std::string& id_or_name) const;  //!< by varID or name, -1 if absent
  const std::vector<CheckCase>& check_cases() const { return checks_; }
  const std::string& file() const { return file_; }

  //! Values of all variables (by index) for the given inputs (by variable index); variables
  //! without a value are NaN. Inputs not given take their initialValue (or 0).
  std::vector<double> evaluate(const std::vector<std::pair<int, double>>& inputs) const;
  //! Runs a check case: the largest |computed - expected| - tol over its outputs (<= 0: pass),
  //! and the message of the worst output.
  double run_check(const CheckCase& c, std::string* worst = nullptr) const;

  struct Impl;

 private:
  std::string file_;
  std::vector<Variable> vars_;
  std::vector<CheckCase> checks_;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace fdyn
