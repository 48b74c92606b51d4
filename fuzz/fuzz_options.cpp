// Fuzz target: the command-line option parser (parse_option_number / parse_option_range), the
// path every numeric option of fdyn takes. Input: lines; the first byte picks the unit dimension,
// each line is one option value, consecutive triples also form FROM TO STEP ranges. Only
// fdyn::InputError may come out; every accepted value must be finite and inside its range.
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "fdyn/io/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > 4096) return -1;
  constexpr fdyn::Dim kDims[] = {fdyn::Dim::none, fdyn::Dim::angle, fdyn::Dim::velocity, fdyn::Dim::length,
                                 fdyn::Dim::rotor_speed, fdyn::Dim::density, fdyn::Dim::time, fdyn::Dim::frequency};
  const fdyn::Dim d = kDims[data[0] % (sizeof kDims / sizeof kDims[0])];
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::vector<std::string> values;
  std::size_t b = 0;
  for (std::size_t i = 0; i <= text.size(); ++i)
    if (i == text.size() || text[i] == '\n') {
      values.push_back(text.substr(b, i - b));
      b = i + 1;
    }
  for (const auto& v : values) {
    try {
      const double x = fdyn::parse_option_number("--x", v, d, -1e6, 1e6);
      if (!std::isfinite(x) || x < -1e6 || x > 1e6) std::abort();
    } catch (const fdyn::InputError&) {
    }
  }
  for (std::size_t i = 0; i + 3 <= values.size(); i += 3) {
    try {
      const auto r = fdyn::parse_option_range("--x", {values[i], values[i + 1], values[i + 2]}, d, -1e3, 1e3, 1000);
      if (r.empty() || r.size() > 1000) std::abort();
      for (double x : r)
        if (!std::isfinite(x)) std::abort();
    } catch (const fdyn::InputError&) {
    }
  }
  return 0;
}
