"""RodEnv and MdpEnv pass the env checker (Gymnasium's check_env's checks)."""

import numpy as np
import pytest

import kicker
from conftest import first_allowed
from env_checker import check_env


def test_rod_env_passes_the_env_checker(rod_env):
    rng = np.random.default_rng(0)
    # a fixed action sequence: the same for every rollout
    actions = [rod_env.action_space.low + (rod_env.action_space.high - rod_env.action_space.low) * rng.random(16)
               for _ in range(40)]

    def policy(obs, info):  # a function of the control cycle since reset
        return actions[info["cycle"] % len(actions)]

    check_env(rod_env, policy, steps=30)


def test_mdp_env_passes_the_env_checker(mdp_env):
    check_env(mdp_env, lambda obs, info: first_allowed(info), steps=15)


def test_rod_env_spaces_are_the_documented_layout(rod_env):
    assert rod_env.action_space.shape == (16,)
    assert rod_env.observation_space.shape == (21,)
    assert rod_env.action_space.dtype == np.float64
    np.testing.assert_array_equal(rod_env.action_space.low[:4], [-1.0, -np.pi, 0.0, 0.0])
    np.testing.assert_array_equal(rod_env.action_space.high[:4], [1.0, np.pi, 1.0, 1.0])
    assert rod_env.metadata["render_fps"] == 50


def test_mdp_env_spaces_are_discrete(mdp_env):
    assert mdp_env.observation_space.n == 149
    assert mdp_env.action_space.n > 10
    assert mdp_env.state_name(0) != mdp_env.state_name(1)
    assert isinstance(mdp_env.action_name(0), str)


def test_rod_env_reset_options_place_the_ball(rod_env):
    obs, info = rod_env.reset(seed=1, options={"ball_position": [0.1, 0.05, 0.0175], "ball_velocity": [0, 0, 0]})
    np.testing.assert_allclose(info["ball_position"][:2], [0.1, 0.05], atol=1e-9)
    np.testing.assert_allclose(info["ball_velocity"], [0, 0, 0], atol=1e-9)


def test_rod_env_episode_ends_truncated_at_the_time_limit():
    env = kicker.RodEnv(episode_seconds=0.1, serve={"speed_range": [0.0, 0.0]})
    env.reset(seed=3)
    hold = np.zeros(16)
    ends = []
    for _ in range(10):
        _, _, terminated, truncated, info = env.step(hold)
        ends.append((terminated, truncated, info["truncation"]))
        if terminated or truncated:
            break
    assert ends[-1] == (False, True, "time_limit")
    assert len(ends) == 5  # 0.1 s at 50 Hz


def test_gymnasium_make_works_when_gymnasium_is_importable():
    gym = pytest.importorskip("gymnasium")
    env = gym.make("Kicker/MdpEnv-v0", episode_seconds=20.0)
    obs, info = env.reset(seed=1)
    assert env.observation_space.contains(obs)
    assert isinstance(env.unwrapped, gym.Env)
    env.close()
