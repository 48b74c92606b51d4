// Fuzz target: the 1-D and 2-D table readers (the `t1` and `t2` fields of the input).
#include "fdyn/math/table.hpp"
#include "fdyn/io/table_reader.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fdyn::fuzz::run_loader(data, size, [](const fdyn::ConfigNode& root) {
    if (auto t = root.get("t1")) {
      const auto tab = fdyn::read_table1d(*t, fdyn::Dim::angle, fdyn::Dim::none);
      (void)tab(0.3);
    }
    if (auto t = root.get("t2")) {
      const auto tab = fdyn::read_table2d(*t, fdyn::Dim::angle, fdyn::Dim::angle, fdyn::Dim::none);
      (void)tab(0.1, -0.2);
    }
  });
}
