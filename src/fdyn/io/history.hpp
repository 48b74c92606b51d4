#pragma once
//! A time history: named columns ("name (unit)"), rows at the output rate. Column 0 is "t (s)".
#include <string>
#include <vector>

#include "fdyn/io/signal.hpp"

namespace fdyn {

struct History {
  std::vector<Signal> columns;  //!< columns[0] = {"t", "s"}
  std::vector<double> data;     //!< row-major, rows() x columns.size()

  std::size_t cols() const { return columns.size(); }
  std::size_t rows() const { return columns.empty() ? 0 : data.size() / columns.size(); }
  double at(std::size_t row, std::size_t col) const { return data[row * columns.size() + col]; }
  //! Index of a column by name ("alpha") or by header ("alpha (deg)"), -1 if absent.
  int find(const std::string& name) const;
  //! A whole column by name; throws std::out_of_range naming the missing column.
  std::vector<double> column(const std::string& name) const;
  void append(const double* row) { data.insert(data.end(), row, row + columns.size()); }
};

}  // namespace fdyn
