// MdpEnv: the MDP as a Gymnasium-style environment — one step per decision,
// masks, rewards and termination as SPEC §5 defines them, transitions that
// obey the modules, same seed same episode, and the vector env.
#include "kicker/env/gym/mdp_env.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "../world/world_test_util.h"

#include "kicker/env/mdp/selector.h"
#include "kicker/env/world/geometry.h"

namespace kicker {
namespace {

MdpEnvConfig config(const std::string& opponent = "clear") {
  MdpEnvConfig c = MdpEnvConfig::load(std::filesystem::path(KICKER_SOURCE_DIR) / "configs" / "mdp_env.json");
  c.opponent = opponent;
  c.episode_seconds = 60;
  return c;
}

struct Played {
  std::vector<int> observations;
  std::vector<double> rewards;
  std::vector<Transition> transitions;
  bool operator==(const Played& o) const {
    if (observations != o.observations || rewards != o.rewards || transitions.size() != o.transitions.size())
      return false;
    for (std::size_t i = 0; i < transitions.size(); ++i)
      if (transitions[i].state != o.transitions[i].state || transitions[i].next != o.transitions[i].next ||
          transitions[i].action != o.transitions[i].action)
        return false;
    return true;
  }
};

// random legal actions for `steps` decisions (resetting after an episode)
Played play(MdpEnv& env, std::uint64_t seed, int steps) {
  Played p;
  RandomSelector selector(seed);
  auto [state, info] = env.reset(seed);
  p.observations.push_back(state);
  for (int k = 0; k < steps; ++k) {
    MdpAction a = selector.choose(MdpState{state}, info.action_mask);
    MdpStepResult r = env.step(a.id);
    p.observations.push_back(r.observation);
    p.rewards.push_back(r.reward);
    p.transitions.insert(p.transitions.end(), r.info.transitions.begin(), r.info.transitions.end());
    if (r.terminated || r.truncated) {
      std::tie(state, info) = env.reset(seed + static_cast<std::uint64_t>(k) + 1);
    } else {
      state = r.observation;
      info = std::move(r.info);
    }
  }
  return p;
}

TEST(MdpEnv, SpacesAreDiscreteOverStatesAndActions) {
  MdpEnv env(config());
  EXPECT_EQ(env.observation_space().n, 149);
  EXPECT_EQ(env.action_space().n, env.model().num_actions());
  EXPECT_EQ(env.state_name(0), "GoalkeeperRight0NegativeLock");
  EXPECT_THROW(env.state_name(149), std::out_of_range);
}

TEST(MdpEnv, ResetStopsAtADecisionPointWithAMask) {
  MdpEnv env(config());
  auto [state, info] = env.reset(3);
  EXPECT_GE(state, 0);
  EXPECT_LT(state, 149);
  EXPECT_TRUE(info.action_mask.any()) << env.state_name(state);
  EXPECT_NE(state_set(MdpState{state}), StateSet::Goal);
}

TEST(MdpEnv, TheSameSeedPlaysTheSameEpisode) {
  MdpEnv a(config()), b(config());
  Played pa = play(a, 11, 25), pb = play(b, 11, 25);
  EXPECT_TRUE(pa == pb);
}

TEST(MdpEnv, TheSameSeedPlaysTheSameEpisodeAgainstEveryScriptedOpponent) {
  for (const char* opponent : {"centered", "blocked", "dynamic"}) {
    MdpEnv a(config(opponent)), b(config(opponent));
    EXPECT_TRUE(play(a, 6, 10) == play(b, 6, 10)) << opponent;
  }
}

// reset(seed) on an env that has played before plays as a new env would:
// nothing of an earlier episode (an atomic action's memory, the opponent's
// actions) leaks in. Dynamic is left out on purpose: remembering the robot
// across games is what it is for.
TEST(MdpEnv, TheSameSeedPlaysTheSameEpisodeOnAReusedEnv) {
  for (const char* opponent : {"clear", "centered", "blocked"}) {
    MdpEnv reused(config(opponent)), fresh(config(opponent));
    play(reused, 7, 6);
    EXPECT_TRUE(play(reused, 11, 10) == play(fresh, 11, 10)) << opponent;
  }
}

TEST(MdpEnv, AnActionOutsideTheMaskIsRejectedNamingActionAndState) {
  MdpEnv env(config());
  auto [state, info] = env.reset(5);
  int outside = -1;
  for (int a = 0; a < env.model().num_actions(); ++a)
    if (!info.action_mask.test(MdpAction{a})) {
      outside = a;
      break;
    }
  ASSERT_GE(outside, 0);
  try {
    env.step(outside);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    std::string what = e.what();
    EXPECT_NE(what.find(std::string(env.action_name(outside))), std::string::npos) << what;
    EXPECT_NE(what.find(std::string(env.state_name(state))), std::string::npos) << what;
  }
  EXPECT_THROW(env.step(env.model().num_actions()), std::invalid_argument);
}

// the first action the mask allows
int first_allowed(const MdpEnv& env, const MdpInfo& info) {
  for (int a = 0; a < env.model().num_actions(); ++a)
    if (info.action_mask.test(MdpAction{a})) return a;
  return -1;
}

// throws the ball from (x, 0, z) towards the opponent's goal, then plays
// the step of the first allowed action
MdpStepResult throw_at_the_opponent_goal(MdpEnv& env, double x, double z, double vx, double vz) {
  auto [state, info] = env.reset(3);
  env.sim().place_ball({x, 0.0, z}, {vx, 0.0, vz});
  return env.step(first_allowed(env, info));
}

TEST(MdpEnv, AGoalTheSimulationConfirmsEndsTheEpisode) {
  MdpEnv env(config());
  const double r = env.sim().table().ball.radius;
  MdpStepResult res = throw_at_the_opponent_goal(env, 0.45, r, 2.0, 0.0);
  EXPECT_TRUE(res.terminated);
  EXPECT_EQ(res.observation, kOpponentGoal.id);
  EXPECT_EQ(res.info.goals_for, 1);
  EXPECT_EQ(res.info.goals_overruled, 0);
  EXPECT_EQ(env.sim().goal(), GoalEvent::RobotScored);
}

TEST(MdpEnv, ABallFlyingOverTheEndWallIsNoGoalAndPlayGoesOn) {
  // the camera loses a ball over the goal mouth as it loses a goal; the
  // simulation sees it fly over the crossbar and out of play
  MdpEnv env(config());
  MdpStepResult res = throw_at_the_opponent_goal(env, 0.45, 0.16, 3.0, 0.5);
  EXPECT_EQ(res.info.goals_overruled, 1);
  // served again, the play went on: to the next decision, or to a goal the
  // simulation confirmed
  if (res.terminated) {
    EXPECT_NE(env.sim().goal(), GoalEvent::None);
  } else {
    EXPECT_EQ(res.info.goals_for, 0);
  }
  // the overruled goal left no transition into it
  int into_goal = 0;
  for (const Transition& t : res.info.transitions) into_goal += t.next == kOpponentGoal;
  EXPECT_LE(into_goal, res.info.goals_for);
}

// a still ball by the midfield's right wall, beyond its outer figure's
// reach (moved `dy` along the rod), after reset(3): DoNothing is played
// until the robot sees it lying there in MidfieldRight1KickableStill (the
// teleported ball looks rolling for a moment), or four decisions passed
MdpStepResult still_ball_by_the_midfield_wall(MdpEnv& env, double dy = 0) {
  const TableConfig& t = env.sim().table();
  const RodTypeConfig& rod = t.rod_type(RodRole::Midfield);
  const int start = state_from_name("MidfieldRight1KickableStill")->id;
  const MdpAction nothing = *env.model().action_from_name("DoNothing");
  auto [state, info] = env.reset(3);
  env.sim().place_ball({rod_x(t, Team::Robot, RodRole::Midfield) + 0.01, -2 * rod.spacing - rod.travel - 0.007 + dy,
                        t.ball.radius},
                       {0.0, 0.0, 0.0});
  MdpStepResult r;
  r.info = info;
  for (int k = 0; k < 4 && (k == 0 || r.observation != start); ++k)
    r = env.step(r.info.action_mask.test(nothing) ? nothing.id : first_allowed(env, r.info));
  return r;
}

TEST(MdpEnv, ACombinedDribbleThatCannotReachItsTargetStallsOrLosesTheBallButNeverArrives) {
  // a still ball by the midfield's right wall, beyond its outer figure's
  // reach: no figure gets to its right side, and a dribble to the middle
  // never arrives. Its passes squeeze the ball along the wall and can knock
  // it back past the rod, and the play there is chaotic: a start 0.5 µm
  // away ends otherwise (a difference of 1e-10 m, the solver's tolerance,
  // grows to a millimetre in 8 s of blows), so the specification holds over
  // 16 starts 0.5 µm apart. Each ends in a transition a table learns from:
  // stalled in the midfield's DribbleStart state the ball lies in (its
  // passes no longer move the ball, dribble_retries, or dribble_timeout),
  // or the ball lost to the opponent. (The time-of-possession rule would
  // take the ball first: it is off here, and the next test holds it to the
  // rule.)
  MdpEnvConfig c = config();
  c.player.possession.enabled = false;
  MdpEnv env(c);
  const std::optional<MdpState> start = state_from_name("MidfieldRight1KickableStill");
  const std::optional<MdpAction> to_middle = env.model().action_from_name("Dribble(StillMidfieldMiddle)");
  ASSERT_TRUE(start && to_middle);
  int stalled = 0, lost = 0;
  for (int k = -8; k < 8; ++k) {
    SCOPED_TRACE("start " + std::to_string(k) + " x 0.5 um");
    MdpStepResult r = still_ball_by_the_midfield_wall(env, k * 0.5e-6);
    ASSERT_EQ(r.observation, start->id) << state_name(MdpState{r.observation});
    ASSERT_TRUE(r.info.action_mask.test(*to_middle));
    const double t0 = r.info.sim_seconds;
    r = env.step(to_middle->id);
    std::optional<Transition> dribble;
    for (const Transition& tr : r.info.transitions)
      if (tr.module == Module::Dribble && !tr.credited) dribble = tr;
    if (!dribble) continue;
    EXPECT_EQ(dribble->state, *start);
    const StateInfo& end = state_info(dribble->next);
    if (end.set == StateSet::DribbleStart) {
      ++stalled;
      EXPECT_EQ(end.rod, RodRole::Midfield) << state_name(dribble->next);
      EXPECT_TRUE(end.region == Region::Right1 || end.region == Region::Right0) << state_name(dribble->next);
      // it ended within its timeout (the step then played on to the next decision)
      EXPECT_LE(dribble->duration, env.config().player.dribble_timeout + 0.02) << dribble->duration;
      EXPECT_LE(dribble->duration, r.info.sim_seconds - t0);
    } else {
      ++lost;
      EXPECT_EQ(end.set, StateSet::OpponentStart) << state_name(dribble->next);
    }
    // every still state on the way credited once
    std::set<int> credited;
    for (const Transition& tr : r.info.transitions)
      if (tr.module == Module::Dribble && tr.credited) {
        EXPECT_TRUE(credited.insert(tr.state.id).second) << state_name(tr.state);
      }
  }
  // (whole-table steps: 8 stalls and 8 balls lost; with partial steps 7 and 9)
  std::printf("of 16 starts: %d stalled, %d lost\n", stalled, lost);
  EXPECT_GE(stalled, 4);
  EXPECT_GE(stalled + lost, 15);
}

TEST(MdpEnv, ARobotThatHoldsTheBallTooLongLosesItToTheOpponentAndTheTransitionSaysSo) {
  // the stalling dribble above, chosen again and again: the ball never
  // leaves the midfield's zone, and after the five-man rod's 10 s the
  // referee gives it to the opponent's midfield
  MdpEnv env(config());
  const std::optional<MdpAction> to_middle = env.model().action_from_name("Dribble(StillMidfieldMiddle)");
  const std::optional<MdpAction> nothing = env.model().action_from_name("DoNothing");
  const std::optional<MdpState> start = state_from_name("MidfieldRight1KickableStill");
  ASSERT_TRUE(to_middle && nothing && start);
  MdpStepResult r = still_ball_by_the_midfield_wall(env);
  ASSERT_EQ(r.observation, start->id) << state_name(MdpState{r.observation});
  std::optional<Transition> lost;
  for (int k = 0; k < 20 && r.info.possession_lost == 0 && !r.terminated; ++k) {
    r = env.step(r.info.action_mask.test(*to_middle) ? to_middle->id
                 : r.info.action_mask.test(*nothing) ? nothing->id
                                                     : first_allowed(env, r.info));
    if (r.info.possession_lost > 0)
      for (const Transition& tr : r.info.transitions)
        if (!tr.credited && state_info(tr.next).set == StateSet::OpponentStart && !lost) lost = tr;
  }
  ASSERT_EQ(r.info.possession_lost, 1);
  EXPECT_EQ(r.info.possession_won, 0);
  ASSERT_TRUE(lost.has_value());
  EXPECT_EQ(lost->module, Module::Dribble);
  EXPECT_EQ(state_info(lost->state).rod, RodRole::Midfield);
  EXPECT_EQ(lost->next, opponent_state(RodRole::Midfield));
  EXPECT_TRUE(env.model().possible(lost->state, lost->action, lost->next));
  // held to the rule's limit and not a cycle longer
  const double limit = env.config().player.possession.five_man_rod;
  EXPECT_GE(r.info.longest_possession, limit - env.sim().config().control_period);
  EXPECT_LE(r.info.longest_possession, limit + env.sim().config().control_period);
}

TEST(MdpEnv, RandomPlayNeverHoldsTheBallLongerThanTheRuleAllows) {
  MdpEnvConfig c = config("blocked");
  c.serve.at_rod_fraction = 1.0;  // every serve at rest at a robot rod
  MdpEnv env(c);
  RandomSelector selector(5);
  auto [state, info] = env.reset(5);
  double longest = 0;
  for (int k = 0; k < 150; ++k) {
    MdpStepResult r = env.step(selector.choose(MdpState{state}, info.action_mask).id);
    longest = std::max(longest, r.info.longest_possession);
    if (r.terminated || r.truncated) {
      std::tie(state, info) = env.reset(6 + static_cast<std::uint64_t>(k));
    } else {
      state = r.observation;
      info = std::move(r.info);
    }
  }
  EXPECT_LE(longest, env.config().player.possession.other_rods + env.sim().config().control_period);
}

TEST(MdpEnv, ADeadBallIsServedAgainAndItsWaitIsCountedAsDeadTime) {
  // at rest between the robot attacker's reach and the opponent defender's,
  // with the Clear opponent's rods still: nobody can play it. Served again
  // as in Table 7.3, passed to the robot's attacker
  MdpEnvConfig c = config();
  c.serve.mode = ServeMode::PassToAttacker;
  MdpEnv env(c);
  const TableConfig& t = env.sim().table();
  const double x = 0.5 * (rod_x(t, Team::Robot, RodRole::Attacker) + rod_x(t, Team::Opponent, RodRole::Defender));
  ASSERT_GT(x - rod_x(t, Team::Robot, RodRole::Attacker), rod_reach(t));
  ASSERT_GT(rod_x(t, Team::Opponent, RodRole::Defender) - x, rod_reach(t));
  auto [state, info] = env.reset(3);
  EXPECT_EQ(info.dead_seconds, 0.0);
  const double before = info.sim_seconds;
  env.sim().place_ball({x, 0.0, t.ball.radius}, {0.0, 0.0, 0.0});
  const MdpStepResult res = env.step(first_allowed(env, info));
  // one wait of stall_seconds (to the cycle), then the serve played on
  const double stall = env.config().stall_seconds;
  EXPECT_GE(res.info.dead_seconds, stall);
  EXPECT_LE(res.info.dead_seconds, stall + 2 * env.sim().config().control_period);
  EXPECT_GT(res.info.sim_seconds - before, res.info.dead_seconds);
}
TEST(MdpEnv, TransitionsObeyTheModulesAndRewardsAddUp) {
  MdpEnv env(config());
  const MdpModel& m = env.model();
  RandomSelector selector(2);
  auto [state, info] = env.reset(2);
  int transitions = 0;
  for (int k = 0; k < 60; ++k) {
    MdpAction a = selector.choose(MdpState{state}, info.action_mask);
    MdpStepResult r = env.step(a.id);
    double reward = 0;
    for (const Transition& t : r.info.transitions) {
      ++transitions;
      EXPECT_TRUE(m.possible(t.state, t.action, t.next))
          << module_name(t.module) << " " << state_name(t.state) << " --" << m.action_name(t.action) << "--> "
          << state_name(t.next);
      EXPECT_EQ(module_of(t.state), t.module) << state_name(t.state);
      EXPECT_GE(t.duration, 0.0);
      if (!t.credited) reward += t.next == kOpponentGoal ? 1.0 : t.next == kOwnGoal ? -1.0 : -0.001;
    }
    if (!r.terminated) {
      EXPECT_NEAR(r.reward, reward, 1e-12);
    }
    EXPECT_EQ(r.terminated, is_terminal(MdpState{r.observation}));
    if (r.terminated || r.truncated) {
      std::tie(state, info) = env.reset(100 + static_cast<std::uint64_t>(k));
    } else {
      EXPECT_TRUE(r.info.action_mask.any());
      state = r.observation;
      info = std::move(r.info);
    }
  }
  EXPECT_GT(transitions, 20);
}

TEST(MdpEnv, SingleAndTargetListDribblesEmitOnlyPossibleTransitions) {
  for (DribbleForm form : {DribbleForm::Single, DribbleForm::TargetList}) {
    MdpEnvConfig c = config("centered");
    c.dribble = form;
    MdpEnv env(c);
    Played p = play(env, 4, 30);
    int dribbles = 0;
    for (const Transition& t : p.transitions) {
      EXPECT_TRUE(env.model().possible(t.state, t.action, t.next))
          << dribble_form_name(form) << ": " << state_name(t.state) << " --" << env.model().action_name(t.action)
          << "--> " << state_name(t.next);
      dribbles += t.module == Module::Dribble;
    }
    EXPECT_GT(dribbles, 0) << dribble_form_name(form);
  }
}

TEST(MdpEnv, AVectorEnvGivesTheSameResultsOnOneOrTwoThreads) {
  auto run = [](int threads) {
    MdpVectorEnv venv(3, threads, [](int) { return std::make_unique<MdpEnv>(config()); });
    auto start = venv.reset(9);
    std::vector<RandomSelector> sel;
    for (int i = 0; i < 3; ++i) sel.emplace_back(derive_seed(9, static_cast<std::uint64_t>(i)));
    std::vector<int> states, seen;
    std::vector<MdpInfo> infos;
    for (auto& [s, info] : start) {
      states.push_back(s);
      infos.push_back(info);
    }
    for (int k = 0; k < 8; ++k) {
      std::vector<int> actions;
      for (int i = 0; i < 3; ++i) {
        const auto e = static_cast<std::size_t>(i);
        // an env that ended ignores its next action (it is reset instead)
        actions.push_back(infos[e].action_mask.any() ? sel[e].choose(MdpState{states[e]}, infos[e].action_mask).id : 0);
      }
      const auto& results = venv.step(actions);
      for (int i = 0; i < 3; ++i) {
        const auto& r = results[static_cast<std::size_t>(i)];
        states[static_cast<std::size_t>(i)] = r.result.observation;
        infos[static_cast<std::size_t>(i)] = r.result.info;
        seen.push_back(r.result.observation);
        // an env that just ended is reset by its next step
        if (r.result.terminated || r.result.truncated) {
          infos[static_cast<std::size_t>(i)].action_mask = ActionMask{};
        }
      }
    }
    return seen;
  };
  EXPECT_EQ(run(1), run(2));
}

// the cycle observer sees every 20 ms cycle once, in order (also those of a
// goal waiting for confirmation), and the episode is the same without it
TEST(MdpEnv, TheCycleObserverSeesEveryCycleAndDoesNotChangeTheEpisode) {
  MdpEnv watched(config("blocked")), plain(config("blocked"));
  std::vector<std::int64_t> cycles;
  watched.set_cycle_observer([&](const SimTable& sim) { cycles.push_back(sim.cycle()); });
  const Played with = play(watched, 11, 25), without = play(plain, 11, 25);
  EXPECT_TRUE(with == without);
  ASSERT_FALSE(cycles.empty());
  EXPECT_EQ(cycles.front(), 1);
  // each call sees the next cycle, or the first of a new episode
  for (std::size_t i = 1; i < cycles.size(); ++i)
    ASSERT_TRUE(cycles[i] == cycles[i - 1] + 1 || cycles[i] == 1) << "call " << i << ": cycle " << cycles[i]
                                                                   << " after " << cycles[i - 1];
  EXPECT_EQ(cycles.back(), watched.sim().cycle());
}

TEST(MdpEnv, TheDefaultServeIsTheThrowIn) {
  EXPECT_EQ(config().serve.mode, ServeMode::ThrowIn);
  EXPECT_EQ(serve_mode_from_name("pass_to_attacker"), ServeMode::PassToAttacker);
  EXPECT_EQ(serve_mode_from_name("pass_from_defender"), ServeMode::PassFromDefender);
  EXPECT_STREQ(serve_mode_name(ServeMode::PassFromDefender), "pass_from_defender");
  EXPECT_FALSE(serve_mode_from_name("penalty").has_value());
}

// Table 7.3's setting: the ball leaves just in front of the opponent
// attacker (out of its figures' reach), rolling without slip straight along +x at a configured speed, at
// a y inside the reach of the robot attacker's figures, and rolls on to it
TEST(MdpEnv, PassToAttackerServeRollsTheBallFromTheOpponentAttackerToTheRobotsAttacker) {
  MdpEnvConfig c = config("clear");
  c.serve.mode = ServeMode::PassToAttacker;
  const MdpEnvConfig::Serve& s = c.serve;
  const TableConfig& t = c.sim.table;
  const double x_from = rod_x(t, Team::Opponent, RodRole::Attacker);
  const double x_to = rod_x(t, Team::Robot, RodRole::Attacker);
  const std::array<double, 2> reach = figures_y_reach(t, RodRole::Attacker);
  SimTable sim(c.sim);
  sim.set_opponent(default_opponent_factory()(c));
  std::mt19937_64 rng(3);
  for (std::uint64_t k = 0; k < 8; ++k) {
    sim.reset(k);
    // the robot's figures turned up out of the ball's way
    RodCommands up{};
    for (int r = 0; r < kRodsPerTeam; ++r) {
      sim.place_rod(Team::Robot, static_cast<RodRole>(r), 0.0, c.actions.angles.up);
      up[r].angle = c.actions.angles.up;
    }
    serve_ball(s, rng, sim);
    const BallState b = sim.ball();
    // in front of the opponent attacker, just out of its figures' reach
    EXPECT_NEAR(b.position.x, x_from + rod_reach(t) + s.pass_release_gap, 1e-9);
    EXPECT_GT(b.position.x - x_from, rod_reach(t));
    EXPECT_LT(b.position.x - x_from, rod_reach(t) + 0.02);
    EXPECT_NEAR(b.position.z, t.ball.radius, 1e-9);
    EXPECT_GE(b.position.y, reach[0] + s.pass_y_margin - 1e-9);
    EXPECT_LE(b.position.y, reach[1] - s.pass_y_margin + 1e-9);
    EXPECT_GE(b.velocity.x, s.pass_speed_lo - 1e-9);
    EXPECT_LE(b.velocity.x, s.pass_speed_hi + 1e-9);
    EXPECT_EQ(b.velocity.y, 0.0);
    EXPECT_NEAR(b.angular_velocity.y * t.ball.radius, b.velocity.x, 1e-9);  // no slip
    // it arrives at the attacker's axis, still inside the figures' reach
    bool arrived = false;
    for (int i = 0; i < 100 && !arrived; ++i) {
      sim.write(up);
      arrived = sim.ball().position.x >= x_to;
    }
    EXPECT_TRUE(arrived) << "serve " << k << " stopped at x = " << sim.ball().position.x;
    EXPECT_GT(sim.ball().position.y, reach[0]);
    EXPECT_LT(sim.ball().position.y, reach[1]);
  }
}

// Fig. 7.8's setting: the ball leaves just in front of the opponent
// defender (out of its figures' reach), rolling without slip straight
// along -x at a configured speed, at a y inside the reach of the robot
// attacker's figures, and rolls towards the attacker: on past its axis, or
// (a slow pass) to rest in front of it, within its figures' reach
TEST(MdpEnv, PassFromDefenderServeRollsTheBallFromTheOpponentDefenderToTheRobotsAttacker) {
  MdpEnvConfig c = config("clear");
  c.serve.mode = ServeMode::PassFromDefender;
  const MdpEnvConfig::Serve& s = c.serve;
  const TableConfig& t = c.sim.table;
  const double x_from = rod_x(t, Team::Opponent, RodRole::Defender);
  const double x_to = rod_x(t, Team::Robot, RodRole::Attacker);
  const std::array<double, 2> reach = figures_y_reach(t, RodRole::Attacker);
  SimTable sim(c.sim);
  sim.set_opponent(default_opponent_factory()(c));
  std::mt19937_64 rng(3);
  for (std::uint64_t k = 0; k < 8; ++k) {
    sim.reset(k);
    RodCommands up{};
    for (int r = 0; r < kRodsPerTeam; ++r) {
      sim.place_rod(Team::Robot, static_cast<RodRole>(r), 0.0, c.actions.angles.up);
      up[r].angle = c.actions.angles.up;
    }
    serve_ball(s, rng, sim);
    const BallState b = sim.ball();
    EXPECT_NEAR(b.position.x, x_from - rod_reach(t) - s.defender_release_gap, 1e-9);
    EXPECT_GT(x_from - b.position.x, rod_reach(t));
    EXPECT_GT(b.position.x, x_to);  // between the two rods
    EXPECT_NEAR(b.position.z, t.ball.radius, 1e-9);
    EXPECT_GE(b.position.y, reach[0] + s.defender_y_margin - 1e-9);
    EXPECT_LE(b.position.y, reach[1] - s.defender_y_margin + 1e-9);
    EXPECT_GE(-b.velocity.x, s.defender_speed_lo - 1e-9);
    EXPECT_LE(-b.velocity.x, s.defender_speed_hi + 1e-9);
    EXPECT_EQ(b.velocity.y, 0.0);
    EXPECT_NEAR(b.angular_velocity.y * t.ball.radius, b.velocity.x, 1e-9);  // no slip
    const double x0 = b.position.x;
    bool arrived = false, at_rest = false;
    for (int i = 0; i < 250 && !arrived && !at_rest; ++i) {
      sim.write(up);
      arrived = sim.ball().position.x <= x_to;
      at_rest = std::abs(sim.ball().velocity.x) < t.speed_classes.still;
    }
    EXPECT_TRUE(arrived || at_rest) << "serve " << k;
    EXPECT_LT(sim.ball().position.x, x0 - 0.01) << "serve " << k << ": it rolled towards the attacker";
    EXPECT_LT(sim.ball().position.x - x_to, rod_reach(t)) << "serve " << k;
    EXPECT_GT(sim.ball().position.y, reach[0]);
    EXPECT_LT(sim.ball().position.y, reach[1]);
  }
}

TEST(MdpEnv, AnInvertedPassFromDefenderSpeedRangeIsAConfigErrorNamingFileAndKey) {
  test::ScratchDir dir;
  for (const auto& f : std::filesystem::directory_iterator(test::source_dir() / "configs"))
    std::filesystem::copy(f.path(), dir / f.path().filename(), std::filesystem::copy_options::recursive);
  nlohmann::json j = test::read_json(dir / "mdp_env.json");
  j["serve"]["pass_from_defender"]["speed_range"] = {0.8, 0.4};
  test::write_json(dir / "mdp_env.json", j);
  const std::string msg = test::config_error_of([&] { MdpEnvConfig::load(dir / "mdp_env.json"); });
  EXPECT_CONTAINS(msg, "mdp_env.json");
  EXPECT_CONTAINS(msg, test::key_of("serve.pass_from_defender.speed_range"));
}

TEST(MdpEnv, AnUnknownServeModeIsAConfigErrorNamingFileAndKey) {
  test::ScratchDir dir;
  for (const auto& f : std::filesystem::directory_iterator(test::source_dir() / "configs"))
    std::filesystem::copy(f.path(), dir / f.path().filename(), std::filesystem::copy_options::recursive);
  nlohmann::json j = test::read_json(dir / "mdp_env.json");
  j["serve"]["mode"] = "penalty";
  test::write_json(dir / "mdp_env.json", j);
  const std::string msg = test::config_error_of([&] { MdpEnvConfig::load(dir / "mdp_env.json"); });
  EXPECT_CONTAINS(msg, "mdp_env.json");
  EXPECT_CONTAINS(msg, test::key_of("serve.mode"));
  EXPECT_CONTAINS(msg, "penalty");
}

}  // namespace
}  // namespace kicker
