#pragma once
//! Lookup tables with linear interpolation. Breakpoints must be strictly increasing
//! (checked at construction). Outside the breakpoints the end value is held (clamped); a table
//! that must cover a range (e.g. airfoil data over +-180 deg) checks that when it is loaded.
#include <string>
#include <vector>

namespace fdyn {

class Table1D {
 public:
  Table1D() = default;
  //! Throws std::invalid_argument (sizes differ, < 2 points, not increasing, non-finite).
  Table1D(std::vector<double> x, std::vector<double> y);
  double operator()(double x) const;
  //! Slope dy/dx of the segment containing x (0 outside the range).
  double slope(double x) const;
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  bool empty() const { return x_.empty(); }

 private:
  std::vector<double> x_, y_;
};

//! z(x, y) on a rectangular grid; values row-major: values[i * ny + j] = z(x_i, y_j).
class Table2D {
 public:
  Table2D() = default;
  Table2D(std::vector<double> x, std::vector<double> y, std::vector<double> values);
  double operator()(double x, double y) const;
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  bool empty() const { return x_.empty(); }

 private:
  std::vector<double> x_, y_, v_;
};

}  // namespace fdyn
