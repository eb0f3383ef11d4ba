// Fuzz target: the MJCF generator's input, configs/table.json. A table
// config that loads must generate its MJCF (assets/table.xml) without a
// crash or a non-finite number in the model; a bad one must be a
// ConfigError naming the file.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_util.h"
#include "kicker/env/sim/mjcf_writer.h"
#include "kicker/env/world/table_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = kicker::fuzz::write_input("fuzzed_table.json", data, size);
  kicker::fuzz::expect_clean(file.string(), [&] {
    const kicker::TableConfig t = kicker::TableConfig::load(file);
    for (auto part : {kicker::MjcfPart::Table, kicker::MjcfPart::BallWorld}) {
      const std::string xml = kicker::table_mjcf(t, part);
      if (xml.find("nan") != std::string::npos || xml.find("inf") != std::string::npos) {
        std::fprintf(stderr, "the MJCF of a valid table config holds a non-finite number\n");
        std::abort();
      }
    }
  });
  return 0;
}
