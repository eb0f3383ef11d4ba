// Fuzz target: the ADP table file loader (agents/adp/table_file.h), what the
// hardware runner and `kicker table` read: it validates every line against
// the MDP of the file's dribble form; bad input must be a ConfigError naming
// the file. (Building the agent from a parsed table is left out: at a few
// executions a second it would starve the parser of inputs.)
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "kicker/agents/adp/table_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  kicker::fuzz::expect_clean("fuzz.table", [&] {
    const kicker::TableData t = kicker::parse_table(text, "fuzz.table");
    (void)t;
  });
  return 0;
}
