#include "fdyn/io/history.hpp"

#include <stdexcept>

namespace fdyn {

int History::find(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i].name == name || columns[i].column() == name) return static_cast<int>(i);
  return -1;
}

std::vector<double> History::column(const std::string& name) const {
  const int c = find(name);
  if (c < 0) throw std::out_of_range("history has no column '" + name + "'");
  std::vector<double> v(rows());
  for (std::size_t r = 0; r < rows(); ++r) v[r] = at(r, static_cast<std::size_t>(c));
  return v;
}

}  // namespace fdyn
