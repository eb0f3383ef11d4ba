#include "kicker/agents/training/wire.h"

namespace kicker {
namespace {

// every field of MdpInfo is written below: a new field must be added there
// (and here, with the new size)
static_assert(sizeof(MdpInfo) == 104 || sizeof(void*) != 8, "MdpInfo changed: add its new fields to wire.cc");
static_assert(sizeof(Transition) == 32 || sizeof(void*) != 8, "Transition changed: add its new fields to wire.cc");

void write_info(WireWriter& w, const MdpInfo& i) {
  w.put(i.action_mask.size());
  w.put(static_cast<std::uint32_t>(i.action_mask.words().size()));
  for (std::uint64_t word : i.action_mask.words()) w.put(word);
  w.put(static_cast<std::uint32_t>(i.transitions.size()));
  for (const Transition& t : i.transitions) {
    w.put(static_cast<std::int32_t>(t.module));
    w.put(t.state.id);
    w.put(t.action.id);
    w.put(t.next.id);
    w.put(t.duration);
    w.put(t.kicks);
    w.put(static_cast<std::uint8_t>(t.credited));
  }
  w.put(static_cast<std::int32_t>(i.module));
  w.put(i.sim_seconds);
  w.put(i.kicks);
  w.put(i.goals_for);
  w.put(i.goals_against);
  w.put(i.goals_overruled);
  w.put(i.dead_seconds);
  w.put(i.possession_lost);
  w.put(i.possession_won);
  w.put(i.longest_possession);
}

void read_info(WireReader& in, MdpInfo& i, std::vector<std::uint64_t>& mask) {
  const int bits = in.get<int>();
  mask.resize(in.get<std::uint32_t>());
  for (std::uint64_t& word : mask) word = in.get<std::uint64_t>();
  i.action_mask = ActionMask(mask, bits);
  i.transitions.resize(in.get<std::uint32_t>());
  for (Transition& t : i.transitions) {
    t.module = static_cast<Module>(in.get<std::int32_t>());
    t.state.id = in.get<int>();
    t.action.id = in.get<int>();
    t.next.id = in.get<int>();
    t.duration = in.get<double>();
    t.kicks = in.get<int>();
    t.credited = in.get<std::uint8_t>() != 0;
  }
  i.module = static_cast<Module>(in.get<std::int32_t>());
  i.sim_seconds = in.get<double>();
  i.kicks = in.get<int>();
  i.goals_for = in.get<int>();
  i.goals_against = in.get<int>();
  i.goals_overruled = in.get<int>();
  i.dead_seconds = in.get<double>();
  i.possession_lost = in.get<int>();
  i.possession_won = in.get<int>();
  i.longest_possession = in.get<double>();
}

}  // namespace

void write_report(WireWriter& w, const EnvReport& r) {
  w.put(static_cast<std::uint8_t>(r.over));
  if (r.over) return;
  w.put(static_cast<std::uint8_t>(r.served));
  w.put(r.step.observation);
  w.put(r.step.reward);
  w.put(static_cast<std::uint8_t>(r.step.terminated));
  w.put(static_cast<std::uint8_t>(r.step.truncated));
  write_info(w, r.step.info);
  if (!r.served) return;
  w.put(r.state);
  write_info(w, r.info);
}

void read_report(WireReader& in, EnvReport& r) {
  r.over = in.get<std::uint8_t>() != 0;
  if (r.over) return;
  r.served = in.get<std::uint8_t>() != 0;
  r.step.observation = in.get<int>();
  r.step.reward = in.get<double>();
  r.step.terminated = in.get<std::uint8_t>() != 0;
  r.step.truncated = in.get<std::uint8_t>() != 0;
  read_info(in, r.step.info, r.step_mask);
  if (!r.served) return;
  r.state = in.get<int>();
  read_info(in, r.info, r.served_mask);
}

}  // namespace kicker
