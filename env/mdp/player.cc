#include "kicker/env/mdp/player.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include "kicker/env/mdp/state_classifier.h"
#include "kicker/env/world/geometry.h"

namespace kicker {

namespace {
constexpr std::array<RodRole, kRodsPerTeam> kRods = {RodRole::Goalkeeper, RodRole::Defender,
                                                     RodRole::Midfield, RodRole::Attacker};
int index_of(RodRole r) { return static_cast<int>(r); }
}  // namespace

Player::RodActions::RodActions(RodRole rod, const ActionConfig& c)
    : block(rod, c), soft_block(rod, c, true), clear(rod, c), default_action(rod, c),
      lock_fast(rod, c), lock_slow(rod, c),
      kicks{Kick(rod, c, KickSpeed::Fast, KickDirection::Forward), Kick(rod, c, KickSpeed::Fast, KickDirection::Left),
            Kick(rod, c, KickSpeed::Fast, KickDirection::Right), Kick(rod, c, KickSpeed::Slow, KickDirection::Forward),
            Kick(rod, c, KickSpeed::Slow, KickDirection::Left), Kick(rod, c, KickSpeed::Slow, KickDirection::Right)},
      passes{LockedPass(rod, c, LockedPass::Kind::LongBack, PassDirection::Left),
             LockedPass(rod, c, LockedPass::Kind::LongBack, PassDirection::Right),
             LockedPass(rod, c, LockedPass::Kind::ShortBack, PassDirection::Left),
             LockedPass(rod, c, LockedPass::Kind::ShortBack, PassDirection::Right),
             LockedPass(rod, c, LockedPass::Kind::Parallel, PassDirection::Left),
             LockedPass(rod, c, LockedPass::Kind::Parallel, PassDirection::Right)},
      touches{Touch(rod, c, PassDirection::Left), Touch(rod, c, PassDirection::Right)},
      flat_touches{Touch(rod, c, PassDirection::Left), Touch(rod, c, PassDirection::Right)},
      tap(rod, c, KickSpeed::Slow, KickDirection::Forward) {
  tap.set_reach_beyond_bands(true);
  for (Touch& t : flat_touches) t.set_roll_to_lock(false);
}

Player::Player(const TableConfig& table, const WorldModelConfig& world, const ActionConfig& actions,
               const PlayerConfig& config, const MdpModel& model)
    : table_(table), action_config_(actions), config_(config), model_(model), world_(table, world),
      trace_(std::getenv("KICKER_PLAYER_TRACE") != nullptr) {
  transitions_.reserve(64);
  decision_mask_.assign(model_.mask(MdpState{0}).words().size(), 0);
  reset();
}

void Player::reset() {
  // every atomic action afresh: what an action remembers (LockFast's side,
  // a kick's wind-up, …) belongs to one episode, so that reset() plays as a
  // new Player would (same seed, same episode on a reused env)
  // rebuilt in place: a planner resets a Player for every playout, and the
  // actions' storage is allocated once, in the first reset
  if (rods_.empty()) {
    for (RodRole r : kRods) rods_.push_back(std::make_unique<RodActions>(r, action_config_));
  } else {
    for (RodRole r : kRods) {
      RodActions* a = rods_[static_cast<std::size_t>(r)].get();
      std::destroy_at(a);
      std::construct_at(a, r, action_config_);
    }
  }
  cur_ = Running{};
  dr_ = Dribbling{};
  dr_.intermediates.reserve(32);
  decision_ = MdpState{};
  decision_module_ = Module::Opponent;
  world_.reset();
  possession_.reset();
  active_.fill(nullptr);
  wanted_.fill(nullptr);
  status_.fill(ActionStatus::Running);
  free_play();
  start_in_.reset();
  terminal_.reset();
  transitions_.clear();
  kicks_total_ = 0;
  abandoned_ = 0;
}

const char* Player::mode_name() const {
  switch (mode_) {
    case Mode::Free: return "free";
    case Mode::Opponent: return "opponent";
    case Mode::Kick: return "kick";
    case Mode::DoNothing: return "do_nothing";
    case Mode::Dribble:
      return dr_.phase == DribblePhase::Plan ? "dribble/plan" : dr_.phase == DribblePhase::Pass ? "dribble/pass" : "dribble/lock";
    case Mode::Done: return "done";
  }
  return "?";
}

void Player::abandon() {
  if (mode_ == Mode::Done) return;
  if (mode_ != Mode::Free) {
    ++abandoned_;
    if (trace_)
      std::fprintf(stderr, "[player %.2f] abandon %s from %s after %.2f s\n", world_.time(), mode_name(),
                   std::string(state_name(cur_.start)).c_str(), world_.time() - cur_.t0);
  }
  possession_.reset();  // a new ball in play
  free_play();
}

void Player::concede(MdpState to) {
  if (mode_ == Mode::Done) return;
  if (trace_)
    std::fprintf(stderr, "[player %.2f] possession lost after %.2f s: %s, to %s\n", world_.time(),
                 possession_.held(world_.time()), mode_name(), std::string(state_name(to)).c_str());
  if (awaiting_) {
    // the decision had not started: nothing ran
    awaiting_ = false;
  } else if (mode_ == Mode::Dribble) {
    emit_dribble(to);
  } else if (mode_ != Mode::Free && mode_ != Mode::Opponent) {
    emit(cur_.module, cur_.start, cur_.action, to);
  }
  possession_.reset();
  candidate_.reset();
  candidate_count_ = 0;
  mode_ = Mode::Free;
  start_from(to);
}

ActionMask Player::mask() const { return ActionMask(decision_mask_, model_.num_actions()); }

// no module runs and no decision waits: the next settled state starts one
void Player::free_play() {
  mode_ = Mode::Free;
  awaiting_ = false;
  candidate_.reset();
  candidate_count_ = 0;
}

void Player::overrule_goal() {
  if (!terminal_) return;
  if (trace_)
    std::fprintf(stderr, "[player %.2f] goal %s overruled\n", world_.time(), std::string(state_name(*terminal_)).c_str());
  transitions_.erase(transitions_.begin() + static_cast<std::ptrdiff_t>(std::min(goal_transitions_from_, transitions_.size())),
                     transitions_.end());
  terminal_.reset();
  world_.reset();
  free_play();
}

// ---- rods ------------------------------------------------------------------

// the action a rod runs this cycle; an action newly chosen starts afresh
// when the rods tick (choosing it again within the cycle does not restart it)
void Player::run(RodRole rod, AtomicAction* action) { wanted_[index_of(rod)] = action; }

ActionStatus Player::tick_rods(RodCommands& commands) {
  for (RodRole r : kRods) {
    const int i = index_of(r);
    if (wanted_[i] != active_[i]) {
      active_[i] = wanted_[i];
      if (active_[i]) active_[i]->reset();
    }
    status_[i] = active_[i] ? active_[i]->tick(world_, commands) : ActionStatus::Running;
  }
  return status_[index_of(cur_.rod)];
}

template <class A>
void Player::all(A RodActions::*which) {
  for (RodRole r : kRods) run(r, &(rods_[index_of(r)].get()->*which));
}

AtomicAction* Player::kick_action(RodRole rod, BasicAction kick) {
  return &rods_[index_of(rod)]->kicks[static_cast<std::size_t>(static_cast<int>(kick))];
}

AtomicAction* Player::pass_action(RodRole rod, BasicAction pass) {
  int i = static_cast<int>(pass) - static_cast<int>(kFirstPass);
  RodActions& a = *rods_[index_of(rod)];
  if (i < 6) return &a.passes[static_cast<std::size_t>(i)];
  // a dribble to a Still target keeps the touched ball in the kick-able band
  if (mode_ == Mode::Dribble && !dr_.pass && still_target()) return &a.flat_touches[static_cast<std::size_t>(i - 6)];
  return &a.touches[static_cast<std::size_t>(i - 6)];
}

bool Player::still_target() const {
  std::span<const MdpState> targets = model_.dribble_targets(cur_.action);
  return !targets.empty() && state_info(targets.front()).kind == StateKind::Still;
}

// the next robot rod in the direction the ball rolls
std::optional<RodRole> Player::rolls_to() const {
  const double x = world_.ball().x, vx = world_.ball_velocity().x;
  std::optional<RodRole> best;
  double best_d = 1e9;
  for (RodRole r : kRods) {
    double d = (world_.rod_x(r) - x) * (vx >= 0 ? 1 : -1);
    if (d > -table_.bands.lock_outer && d < best_d) {
      best_d = d;
      best = r;
    }
  }
  return best;
}

// rods ahead of x turn up, so the robot's own shot passes
void Player::clear_ahead_of(double x) {
  for (RodRole r : kRods)
    if (world_.rod_x(r) > x + table_.bands.lock_outer) run(r, &rods_[index_of(r)]->clear);
}

// the reactive rules between MDP states (thesis §6.3.3)
void Player::transient() {
  if (!world_.ball_known()) {
    all(&RodActions::default_action);
    return;
  }
  const Situation& s = world_.situation();
  const bool forwards = world_.ball_velocity().x > table_.speed_classes.slow;
  all(&RodActions::block);
  if (s.controller == Controller::Opponent) {
    all(&RodActions::soft_block);
  } else if (s.speed == SpeedClass::Fast) {
    if (config_.transient.soft_block_fast) all(&RodActions::soft_block);
  } else if (s.speed == SpeedClass::Medium) {
    if (config_.transient.soft_block_fast) all(&RodActions::soft_block);
    std::optional<RodRole> to = rolls_to();
    if (config_.transient.lock_fast_medium && to) run(*to, &rods_[index_of(*to)]->lock_fast);
  } else if (s.controller == Controller::Robot) {
    if (config_.transient.lock_slow_slow) run(s.rod, &rods_[index_of(s.rod)]->lock_slow);
  } else {
    std::optional<RodRole> to = rolls_to();
    if (config_.transient.lock_fast_medium && to) run(*to, &rods_[index_of(*to)]->lock_fast);
  }
  if (config_.transient.clear_ahead && forwards && s.speed != SpeedClass::Slow) clear_ahead_of(world_.ball().x);
  // a dead ball: at rest, nobody's, but ahead of a robot rod within reach
  if (config_.transient.tap_dead_balls && s.speed == SpeedClass::Still && s.controller == Controller::Nobody) {
    for (RodRole r : kRods) {
      const double dx = world_.dx(r);
      if (dx > table_.bands.lock_outer && dx < rod_reach(table_)) run(r, &rods_[index_of(r)]->tap);
    }
  }
}

// ---- modules ---------------------------------------------------------------

// a state counts once classify_end has given it settle_cycles times in a row
std::optional<MdpState> Player::settled(std::optional<MdpState> now) {
  if (now != candidate_) {
    candidate_ = now;
    candidate_count_ = 0;
  }
  if (!now) return std::nullopt;
  ++candidate_count_;
  if (candidate_count_ >= config_.settle_cycles || is_terminal(*now)) return now;
  return std::nullopt;
}

void Player::emit(Module m, MdpState s, MdpAction a, MdpState next, bool credited) {
  if (trace_)
    std::fprintf(stderr, "[player %.2f] %s %s --%s--> %s%s\n", world_.time(), module_name(m),
                 std::string(state_name(s)).c_str(), std::string(model_.action_name(a)).c_str(),
                 std::string(state_name(next)).c_str(), credited ? " (credited)" : "");
  Transition t;
  t.module = m;
  t.state = s;
  t.action = a;
  t.next = next;
  t.duration = world_.time() - cur_.t0;
  t.kicks = credited ? 0 : cur_.kicks;
  t.credited = credited;
  transitions_.push_back(t);
}

// the running module ends in `next`, and play goes on from there
void Player::end_module(MdpState next) {
  emit(cur_.module, cur_.start, cur_.action, next);
  mode_ = Mode::Free;
  start_from(next);
}

void Player::start_from(MdpState state) {
  start_in_.reset();
  cur_ = Running{};
  cur_.start = state;
  cur_.t0 = world_.time();
  const StateInfo& info = state_info(state);
  if (info.rod && info.team == Team::Robot) cur_.rod = *info.rod;
  switch (info.set) {
    case StateSet::Goal:
      terminal_ = state;
      mode_ = Mode::Done;
      return;
    case StateSet::OpponentStart:
      cur_.module = Module::Opponent;
      cur_.action = to_action(BasicAction::SoftBlock);
      mode_ = Mode::Opponent;
      return;
    default:
      break;
  }
  // a decision point: KickImmediately, Dribble or DribbleKick
  std::optional<Module> m = module_of(state);
  if (!m) return;
  awaiting_ = true;
  decision_ = state;
  decision_module_ = *m;
  const ActionMask applicable = model_.mask(state);
  std::copy(applicable.words().begin(), applicable.words().end(), decision_mask_.begin());
  const MdpAction nothing = to_action(BasicAction::DoNothing);
  if (applicable.test(nothing) && applicable.count() > 1 &&
      !may_hold(config_.possession, possession_, world_.time()))
    decision_mask_[static_cast<std::size_t>(nothing.id / 64)] &= ~(std::uint64_t{1} << (nothing.id % 64));
}

void Player::decide(MdpAction action) {
  if (!awaiting_) throw std::logic_error("Player::decide: no decision is pending");
  if (!model_.valid(action) || !mask().test(action))
    throw std::invalid_argument("action " + (model_.valid(action) ? std::string(model_.action_name(action))
                                                                    : "#" + std::to_string(action.id)) +
                                " does not apply in state " + std::string(state_name(decision_)));
  awaiting_ = false;
  cur_.module = decision_module_;
  cur_.start = decision_;
  cur_.action = action;
  cur_.t0 = world_.time();
  cur_.kicks = 0;
  cur_.kicked = false;
  const ActionInfo& info = model_.action_info(action);
  switch (info.kind) {
    case ActionKind::Kick:
      mode_ = Mode::Kick;
      ++cur_.kicks;
      ++kicks_total_;
      break;
    case ActionKind::DoNothing:
      mode_ = Mode::DoNothing;
      break;
    case ActionKind::Dribble:
      mode_ = Mode::Dribble;
      dr_.phase = info.basic ? DribblePhase::Pass : DribblePhase::Plan;
      dr_.pass = info.basic;
      dr_.sub = info.basic;
      dr_.sub_t0 = cur_.t0;
      dr_.reached.reset();
      dr_.intermediates.clear();
      dr_.last_still.reset();
      dr_.last_pass_y.reset();
      dr_.retries = 0;
      break;
    default:
      mode_ = Mode::Free;
      break;
  }
  candidate_.reset();
  candidate_count_ = 0;
  status_.fill(ActionStatus::Running);  // nothing has run yet for this action
}

bool Player::tick(const Observation& obs, RodCommands& commands) {
  world_.update(obs);
  possession_.update(table_, world_.time(), world_.ball().x);
  if (mode_ == Mode::Done || awaiting_) return awaiting_;
  // what this cycle emits belongs to the goal, should it end in one
  goal_transitions_from_ = transitions_.size();
  const Situation& s = world_.situation();
  const double elapsed = world_.time() - cur_.t0;

  // a goal ends whatever runs
  if (s.goal_for) {
    MdpState g = *s.goal_for == Team::Robot ? kOpponentGoal : kOwnGoal;
    // a dribble's outcomes are its target and the two looses: a goal
    // during a dribble is the loose in the goal's direction
    if (mode_ == Mode::Dribble)
      emit(Module::Dribble, cur_.start, cur_.action,
           loose_state(cur_.rod, g == kOpponentGoal ? DribbleOutcome::PositiveLoose : DribbleOutcome::NegativeLoose));
    else if (mode_ != Mode::Free)
      emit(cur_.module, cur_.start, cur_.action, g);
    terminal_ = g;
    mode_ = Mode::Done;
    all(&RodActions::default_action);
    tick_rods(commands);
    return false;
  }

  std::optional<MdpState> now = classify_end(s);
  if (start_in_ && mode_ == Mode::Free)
    if (std::optional<MdpState> placed = classify(s, *start_in_)) now = placed;
  std::optional<MdpState> end = settled(now);
  switch (mode_) {
    case Mode::Free:
      transient();
      if (end) start_from(*end);
      break;
    case Mode::Opponent:
      all(&RodActions::soft_block);
      if (end && *end != cur_.start) end_module(*end);
      else if (elapsed > config_.module_timeout) abandon();
      break;
    case Mode::DoNothing:
      transient();
      if (end && *end != cur_.start) end_module(*end);
      else if (elapsed > config_.module_timeout) abandon();
      break;
    case Mode::Kick: {
      all(&RodActions::block);
      run(cur_.rod, kick_action(cur_.rod, *model_.action_info(cur_.action).basic));
      if (status_[index_of(cur_.rod)] == ActionStatus::Done) cur_.kicked = true;
      if (cur_.kicked) {
        // the kick is away: the rods play on reactively until an end state
        transient();
        if (config_.transient.clear_ahead) clear_ahead_of(world_.rod_x(cur_.rod));
      }
      bool left = end && (cur_.kicked || state_info(*end).rod != state_info(cur_.start).rod ||
                          state_info(*end).team != Team::Robot);
      if (end && left) end_module(*end);
      // no kick possible from here (a ball resting behind the rod): the
      // module ends where the ball is, if that is a state
      else if (elapsed > config_.kick_timeout) end && *end != cur_.start ? end_module(*end) : abandon();
      break;
    }
    case Mode::Dribble:
      tick_dribble(end);
      break;
    case Mode::Done:
      break;
  }
  if (awaiting_) return true;
  tick_rods(commands);
  return false;
}

// ---- the Dribble macro actions (thesis §5.1.2, Fig. 5.6, 5.7) ---------------

// Combined-Dribble's next pass from a still or locked ball towards the
// targets: parallel towards another region, back across the rod (through
// the kick-able band) in the target region, Touch when the ball is still in
// the kick-able band
std::optional<BasicAction> Player::plan_pass(MdpState at) const {
  const StateInfo& here = state_info(at);
  if (here.set != StateSet::DribbleStart || !here.region) return std::nullopt;
  std::span<const MdpState> targets = model_.dribble_targets(cur_.action);
  if (targets.empty()) return std::nullopt;
  const int cur = static_cast<int>(*here.region);
  const int want = static_cast<int>(*state_info(targets.front()).region);
  const bool left = want > cur || (want == cur && cur <= static_cast<int>(Region::Middle));
  if (here.kind == StateKind::KickableStill)
    return left ? BasicAction::TouchLeft : BasicAction::TouchRight;
  if (want != cur) return left ? BasicAction::PassParallelLeft : BasicAction::PassParallelRight;
  return left ? BasicAction::PassShortBackLeft : BasicAction::PassShortBackRight;
}

void Player::emit_dribble(MdpState next) {
  emit(Module::Dribble, cur_.start, cur_.action, next);
  // Combined: the intermediate still states start the same dribble too
  for (MdpState s : dr_.intermediates)
    if (s != cur_.start && model_.mask(s).test(cur_.action)) emit(Module::Dribble, s, cur_.action, next, true);
}

MdpState Player::loose_here() const {
  const RodRole rod = cur_.rod;
  return loose_state(rod, world_.ball().x < world_.rod_x(rod) ? DribbleOutcome::NegativeLoose
                                                              : DribbleOutcome::PositiveLoose);
}

void Player::finish_dribble(MdpState next) {
  const bool single = dr_.pass.has_value();
  emit_dribble(next);
  // Single: every target reached after the pass is credited to (pass, target)
  if (single) {
    for (MdpAction a : model_.actions(cur_.start)) {
      const ActionInfo& ai = model_.action_info(a);
      if (ai.kind != ActionKind::Dribble || ai.basic != dr_.pass || a == cur_.action) continue;
      std::span<const MdpState> ts = model_.dribble_targets(a);
      for (MdpState t : ts)
        if (dr_.reached.test(static_cast<std::size_t>(t.id)) && ts.size() == 1)
          emit(Module::Dribble, cur_.start, a, t, true);
    }
  }
  mode_ = Mode::Free;
  start_from(next);
}

void Player::fail_dribble(std::optional<MdpState> at) {
  // a dribble whose passes no longer move the ball (dribble_retries), or
  // still at its rod after dribble_timeout, cannot take it to the target (a
  // figure at its travel limit) and has failed, so that a table learns it:
  // Stopped in the state the ball is in, `at`, one of the rod's
  // DribbleStartStates; lost on the side the ball lies when it is in none.
  // Play goes on as after an abandoned module
  std::optional<MdpState> next;
  if (at) next = model_.dribble_end(cur_.start, cur_.action, DribbleOutcome::Stopped, *at);
  if (!next) next = loose_here();
  if (trace_)
    std::fprintf(stderr, "[player %.2f] dribble failed from %s after %.2f s, ball in %s\n", world_.time(),
                 std::string(state_name(cur_.start)).c_str(), world_.time() - cur_.t0,
                 at ? std::string(state_name(*at)).c_str() : "no DribbleStart state");
  emit_dribble(*next);
  free_play();
}

void Player::tick_dribble(std::optional<MdpState> end) {
  const RodRole rod = cur_.rod;
  RodActions& ra = *rods_[index_of(rod)];
  const double elapsed = world_.time() - cur_.t0;
  std::span<const MdpState> targets = model_.dribble_targets(cur_.action);
  all(&RodActions::block);

  // success: the ball in (one of) the target KickStart state(s)
  std::optional<MdpState> ks = classify(world_.situation(), StateSet::KickStart);
  if (ks && state_info(*ks).rod == rod) {
    dr_.reached.set(static_cast<std::size_t>(ks->id));
    for (MdpState t : targets)
      if (t == *ks) {
        finish_dribble(*ks);
        return;
      }
  }
  // a loss: the ball settled somewhere this rod does not control
  if (end) {
    const StateInfo& e = state_info(*end);
    bool ours = e.team == Team::Robot && e.rod == rod;
    if (!ours) {
      // the looses stand for where the ball went; play goes on from there
      emit_dribble(loose_here());
      mode_ = Mode::Free;
      start_from(*end);
      return;
    }
  }
  if (elapsed > config_.dribble_timeout) {
    // the ball still in this rod's bands: the dribble failed, stalled where
    // the ball is or, while a pass moves it, where it last lay still;
    // elsewhere (nobody's) it is dropped without a transition
    if (world_.ball_known() && world_.band(rod) != Band::None) {
      std::optional<MdpState> at = end ? end : classify(world_.situation(), StateSet::DribbleStart);
      if (at && !(state_info(*at).rod == rod && state_info(*at).set == StateSet::DribbleStart)) at.reset();
      if (!at) at = dr_.last_still;
      fail_dribble(at);
    } else {
      abandon();
    }
    return;
  }
  switch (dr_.phase) {
    case DribblePhase::Plan: {
      // Combined: the ball is still or locked here; the next pass
      std::optional<MdpState> at = end ? end : classify(world_.situation(), StateSet::DribbleStart);
      if (!at || state_info(*at).rod != rod || state_info(*at).set != StateSet::DribbleStart) {
        run(rod, &ra.lock_slow);
        break;
      }
      if (*at != cur_.start && std::find(dr_.intermediates.begin(), dr_.intermediates.end(), *at) == dr_.intermediates.end())
        dr_.intermediates.push_back(*at);
      dr_.last_still = *at;
      // a still ball in a lock band is locked first
      const StateKind kind = state_info(*at).kind;
      if (kind == StateKind::NegativeLockStill || kind == StateKind::PositiveLockStill) {
        run(rod, &ra.lock_slow);
        break;
      }
      dr_.sub = plan_pass(*at);
      if (!dr_.sub) {
        abandon();
        return;
      }
      // the previous pass left the ball where it was (a figure at its travel
      // limit cannot get beside it): tried again, then given up
      const double y = world_.ball().y;
      const bool stuck = dr_.last_pass_y && std::abs(y - *dr_.last_pass_y) < action_config_.motion.aligned;
      dr_.retries = stuck ? dr_.retries + 1 : 0;
      dr_.last_pass_y = y;
      if (dr_.retries > config_.dribble_retries) {
        fail_dribble(*at);
        return;
      }
      dr_.phase = DribblePhase::Pass;
      dr_.sub_t0 = world_.time();
      if (trace_)
        std::fprintf(stderr, "[player %.2f] dribble %s from %s: %s\n", world_.time(),
                     std::string(model_.action_name(cur_.action)).c_str(), std::string(state_name(*at)).c_str(),
                     basic_action_name(*dr_.sub));
      run(rod, pass_action(rod, *dr_.sub));
      break;
    }
    case DribblePhase::Pass: {
      run(rod, pass_action(rod, *dr_.sub));
      ActionStatus st = status_[index_of(rod)];
      if (st != ActionStatus::Running || world_.time() - dr_.sub_t0 > config_.pass_timeout) {
        dr_.phase = DribblePhase::Lock;
        run(rod, &ra.lock_slow);
      }
      break;
    }
    case DribblePhase::Lock: {
      run(rod, &ra.lock_slow);
      // stopped at this rod: Single ends here, Combined passes again
      if (end && state_info(*end).set == StateSet::DribbleStart && state_info(*end).rod == rod) {
        if (dr_.pass) {
          finish_dribble(*end);
          return;
        }
        dr_.phase = DribblePhase::Plan;
      }
      break;
    }
  }
}

}  // namespace kicker
