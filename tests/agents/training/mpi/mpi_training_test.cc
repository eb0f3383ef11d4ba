// Training and evaluation across MPI ranks: the table of `mpirun -n K`
// training is the table of one process with the same seed and envs, bit
// for bit, whatever K and the threads of each rank; the totals of an
// evaluation spread over the ranks are those of one process.
#include <gtest/gtest.h>

#include "../../../world/world_test_util.h"
#include "kicker/agents/training/mpi/mpi_evaluate.h"
#include "kicker/agents/training/mpi/mpi_round_envs.h"

namespace kicker {
namespace {

MpiComm world() { return MpiComm::of(MPI_COMM_WORLD); }

MdpEnvConfig env_config() {
  MdpEnvConfig c = MdpEnvConfig::load(test::config_path("mdp_env.json"));
  c.opponent = "blocked";
  return c;
}

AdpConfig adp_config() { return AdpConfig::load(test::config_path("adp.json")); }

TrainOptions options(int threads) {
  TrainOptions o;
  o.envs = 4;  // not a multiple of 3: ranks hold different numbers of envs
  o.threads = threads;
  o.seed = 5;
  o.round_seconds = 20;
  o.players = 3;  // a new scripted player per env and round
  o.sim_hours = 1e9;
  return o;
}

// rank 0: the table after `rounds` rounds played across the ranks; the
// others serve their envs and return ""
std::string distributed_table(const TrainOptions& o, int rounds, RoundEnvCosts* costs = nullptr) {
  const MpiComm c = world();
  if (c.rank != 0) {
    serve_round_envs(c, env_config(), o);
    return "";
  }
  Trainer t(env_config(), adp_config(), o, std::make_unique<MpiRoundEnvs>(c, env_config(), o));
  while (t.rounds() < rounds) t.play_round();
  if (costs) *costs = t.envs().costs();
  return format_table(t.table());
}

std::string local_table(const TrainOptions& o, int rounds) {
  Trainer t(env_config(), adp_config(), o);
  while (t.rounds() < rounds) t.play_round();
  return format_table(t.table());
}

TEST(MpiTraining, TheTableIsTheOneOfOneProcess) {
  RoundEnvCosts costs;
  const std::string spread = distributed_table(options(1), 2, &costs);
  if (world().rank != 0) return;
  const std::string alone = local_table(options(2), 2);
  EXPECT_EQ(spread, alone);
  // it learned something, in exchanges of which the envs' work is a part
  EXPECT_NE(spread.find("stats.decisions"), std::string::npos);
  EXPECT_GT(costs.exchanges, 2);
  EXPECT_GT(costs.work_seconds, 0);
  EXPECT_LE(costs.slowest_seconds, costs.work_seconds + 1e-9);
  EXPECT_LE(costs.slowest_seconds, costs.exchange_seconds + 1e-9);
}

TEST(MpiTraining, TwoThreadsPerRankGiveTheSameTable) {
  const std::string one = distributed_table(options(1), 1);
  const std::string two = distributed_table(options(2), 1);
  if (world().rank != 0) return;
  EXPECT_EQ(one, two);
  EXPECT_EQ(two, local_table(options(1), 1));
}

TEST(MpiTraining, EnvsAreDealtToRanksInTurn) {
  EXPECT_EQ(envs_of_rank(7, 0, 3), (std::vector<int>{0, 3, 6}));
  EXPECT_EQ(envs_of_rank(7, 2, 3), (std::vector<int>{2, 5}));
  EXPECT_TRUE(envs_of_rank(2, 2, 3).empty());
}

TEST(MpiEvaluate, TheTotalsAreThoseOfOneProcess) {
  MdpEnvConfig env = env_config();
  env.episode_seconds = 20;  // short games
  SelectorFactory random = [](int, std::uint64_t seed) { return std::make_unique<RandomSelector>(seed); };
  EvalOptions o;
  o.games = 5;
  o.seed = 3;
  o.threads = 1;
  o.players = 2;
  int own = 0;
  const PlayStats spread = evaluate_distributed(world(), env, random, o, [&](int done) { own = done; });
  EXPECT_EQ(own, static_cast<int>(games_of_rank(o.games, world().rank, world().size).size()));
  if (world().rank != 0) {
    EXPECT_EQ(spread.games, 0);
    return;
  }
  const PlayStats alone = evaluate(env, random, o);
  EXPECT_EQ(spread.games, 5);
  EXPECT_GT(spread.decisions, 0);
  EXPECT_EQ(spread.to_json(), alone.to_json());
  EXPECT_EQ(spread.sim_seconds, alone.sim_seconds);
}

}  // namespace
}  // namespace kicker
