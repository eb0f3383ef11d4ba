"""Every config key is settable from Python: overrides reach the C++ config."""

import numpy as np

import kicker


def test_privileged_override_adds_the_truth_to_the_observation():
    env = kicker.RodEnv(privileged=True)
    obs, info = env.reset(seed=1)
    assert env.observation_space.shape == (43,) and obs.shape == (43,)
    np.testing.assert_allclose(obs[21:24], info["ball_position"])


def test_nested_and_dotted_overrides_are_the_same():
    a = kicker.RodEnv(serve={"speed_range": [0.0, 0.0]})
    b = kicker.RodEnv(**{"serve.speed_range": [0.0, 0.0]})
    _, ia = a.reset(seed=2)
    _, ib = b.reset(seed=2)
    np.testing.assert_array_equal(ia["ball_velocity"], [0.0, 0.0, 0.0])
    np.testing.assert_array_equal(ia["ball_position"], ib["ball_position"])


def test_an_override_in_a_referenced_file_reaches_the_simulator():
    # a camera without noise and latency sees the true ball
    env = kicker.RodEnv(sim={"camera": {"noise_sigma": 0.0, "latency_cycles": 0, "drop_probability": 0.0}})
    obs, info = env.reset(seed=3)
    for _ in range(3):
        obs, *_, info = env.step(np.zeros(16))
    np.testing.assert_allclose(obs[1:3], info["ball_position"][:2], atol=1e-12)
    noisy = kicker.RodEnv()
    obs, info = noisy.reset(seed=3)
    for _ in range(3):
        obs, *_, info = noisy.step(np.zeros(16))
    assert np.abs(obs[1:3] - info["ball_position"][:2]).max() > 1e-6


def test_mdp_env_opponent_and_dribble_form_are_settable():
    env = kicker.MdpEnv(opponent="dynamic", dribble="single", episode_seconds=20.0)
    assert env.opponent == "dynamic" and env.dribble == "single"
    combined = kicker.MdpEnv(episode_seconds=20.0)
    assert combined.dribble == "combined"
    assert env.action_space.n != combined.action_space.n


def test_rod_env_opponent_is_settable():
    held = kicker.RodEnv(privileged=True)
    blocked = kicker.RodEnv(privileged=True, opponent="blocked")
    for env in (held, blocked):
        env.reset(seed=4)
    for _ in range(25):
        oh, *_ = held.step(np.zeros(16))
        ob, *_ = blocked.step(np.zeros(16))
    # the opponent's rods (privileged part, slide and angle of each rod) move only when played
    assert not np.allclose(oh[27:], ob[27:])


def test_a_config_file_path_is_accepted(tmp_path):
    env = kicker.RodEnv(config=kicker.configs_dir() / "rod_env.json")
    assert env.action_space.shape == (16,)


def test_import_works_from_any_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    env = kicker.MdpEnv(episode_seconds=20.0)
    state, _ = env.reset(seed=1)
    assert env.observation_space.contains(state)
