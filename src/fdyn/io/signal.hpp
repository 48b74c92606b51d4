#pragma once
//! A named, unit-carrying signal: a state, input or output of a vehicle, a controller's output
//! column, or a column of a time history.
#include <string>

namespace fdyn {

struct Signal {
  std::string name;  //!< e.g. "alpha"
  std::string unit;  //!< e.g. "deg"
  std::string description = {};
  std::string column() const { return name + " (" + unit + ")"; }  //!< CSV header "alpha (deg)"
};

}  // namespace fdyn
