// Fuzz target: the ADP table file loader (agents/adp/table_file.h), what the
// hardware runner and `kicker table` read. A table that parses must also
// build an agent; anything else must be a ConfigError naming the file.
#include <cstdint>
#include <string>

#include "fuzz_util.h"
#include "kicker/agents/adp/table_file.h"
#include "kicker/env/mdp/mdp_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const kicker::MdpModel models[] = {kicker::MdpModel(kicker::DribbleForm::Combined),
                                            kicker::MdpModel(kicker::DribbleForm::Single),
                                            kicker::MdpModel(kicker::DribbleForm::TargetList)};
  const std::string text(reinterpret_cast<const char*>(data), size);
  kicker::fuzz::expect_clean("fuzz.table", [&] {
    kicker::TableData t = kicker::parse_table(text, "fuzz.table");
    const kicker::MdpModel& model = models[static_cast<int>(t.form)];
    kicker::AdpAgent agent = t.make_agent(model, 1);
    (void)agent;
  });
  return 0;
}
