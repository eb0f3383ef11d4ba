"""The ADP agent from Python: trains, evaluates, saves and loads its table,
and chooses for an MdpEnv stepped from Python."""

import numpy as np
import pytest

import kicker


@pytest.fixture
def env():
    return kicker.MdpEnv(opponent="blocked", episode_seconds=30.0)


def test_training_counts_transitions_and_evaluation_plays_the_games(env):
    agent = kicker.AdpAgent(env, seed=1)
    assert agent.transitions == 0
    stats = agent.train(env, games=2, seed=1)
    assert stats["games"] == 2 and stats["transitions"] > 0
    assert agent.transitions == stats["transitions"]
    before = agent.transitions
    ev = agent.evaluate(env, games=2, seed=2)
    assert ev["games"] == 2 and ev["decisions"] > 0
    assert agent.transitions == before  # evaluation does not learn


def test_a_saved_table_loads_with_the_same_policy(env, tmp_path):
    agent = kicker.AdpAgent(env, seed=1)
    agent.train(env, games=2, seed=3)
    agent.iterate_offline()
    agent.save(tmp_path / "t.table", info={"opponent": "blocked"})
    loaded = kicker.AdpAgent.load(tmp_path / "t.table")
    loaded.iterate_offline()
    assert loaded.transitions == agent.transitions and loaded.dribble == "combined"
    for s in range(149):
        assert loaded.policy(s) == agent.policy(s)
        assert loaded.utility(s) == pytest.approx(agent.utility(s), abs=1e-9)


def test_the_agent_chooses_allowed_actions_for_a_python_loop(env):
    agent = kicker.AdpAgent(env, seed=2)
    obs, info = env.reset(seed=4)
    for _ in range(20):
        a = agent.act(obs, info)
        assert info["action_mask"][a] == 1
        obs, _, terminated, truncated, info = env.step(a)
        agent.observe(info["transitions"])
        if terminated or truncated:
            break
    assert agent.transitions > 0


def test_agent_errors_are_python_exceptions(env, tmp_path):
    agent = kicker.AdpAgent(env)
    with pytest.raises(ValueError, match="mask must have shape"):
        agent.choose(0, np.ones(3, dtype=np.int8))
    with pytest.raises(ValueError, match="allows no action"):
        agent.choose(0, np.zeros(env.action_space.n, dtype=np.int8))
    single = kicker.MdpEnv(dribble="single", episode_seconds=10.0)
    with pytest.raises(ValueError, match="dribble form"):
        agent.train(single, games=1)
    (tmp_path / "bad.table").write_text("kicker-mdp-table 1\ndribble combined\n")
    with pytest.raises(kicker.ConfigError, match="bad.table"):
        kicker.AdpAgent.load(tmp_path / "bad.table")
