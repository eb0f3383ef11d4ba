"""Bad input raises a Python exception carrying the C++ message, never a crash."""

import numpy as np
import pytest

import kicker


def test_rod_action_of_the_wrong_length_raises_naming_the_sizes(rod_env):
    rod_env.reset(seed=1)
    with pytest.raises(ValueError, match="action has 15 values, expected 16"):
        rod_env.step(np.zeros(15))


def test_rod_action_of_the_wrong_shape_raises(rod_env):
    rod_env.reset(seed=1)
    with pytest.raises(ValueError, match=r"expected shape \(16,\)"):
        rod_env.step(np.zeros((4, 4)))


def test_rod_action_with_nan_raises_naming_the_element(rod_env):
    rod_env.reset(seed=1)
    a = np.zeros(16)
    a[5] = np.nan
    with pytest.raises(ValueError, match=r"action\[5\] is NaN"):
        rod_env.step(a)


def test_rod_action_that_is_not_numeric_raises(rod_env):
    rod_env.reset(seed=1)
    with pytest.raises((TypeError, ValueError)):
        rod_env.step(["a"] * 16)


def test_out_of_range_rod_action_is_clipped_not_an_error(rod_env):
    rod_env.reset(seed=1)
    obs, *_ = rod_env.step(np.full(16, 100.0))
    assert rod_env.observation_space.contains(obs)


def test_mdp_action_out_of_range_raises(mdp_env):
    mdp_env.reset(seed=1)
    with pytest.raises(ValueError, match="out of range"):
        mdp_env.step(mdp_env.action_space.n + 3)


def test_mdp_step_before_reset_raises():
    env = kicker.MdpEnv(episode_seconds=20.0)
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(0)


def test_mdp_step_after_the_episode_ended_raises():
    env = kicker.MdpEnv(episode_seconds=2.0, opponent="clear")
    _, info = env.reset(seed=1)
    for _ in range(1000):
        _, _, terminated, truncated, info = env.step(int(info["action_mask"].argmax()))
        if terminated or truncated:
            break
    assert terminated or truncated
    with pytest.raises(RuntimeError, match="reset"):
        env.step(int(info["action_mask"].argmax()))


def test_unknown_config_key_raises_config_error_naming_the_key():
    with pytest.raises(kicker.ConfigError, match="key 'episode_secs'") as e:
        kicker.RodEnv(episode_secs=3.0)
    assert "rod_env.json (with overrides)" in str(e.value)
    assert isinstance(e.value, ValueError)


def test_out_of_range_config_value_raises_naming_the_key():
    with pytest.raises(kicker.ConfigError, match="episode_seconds"):
        kicker.RodEnv(episode_seconds=-1.0)


def test_bad_key_in_a_nested_config_file_names_that_file_and_key():
    with pytest.raises(kicker.ConfigError, match=r"sim.json \(with overrides\): key 'camera.noise'"):
        kicker.RodEnv(sim={"camera": {"noise": 0.0}})


def test_unknown_dribble_form_raises_naming_the_key():
    with pytest.raises(kicker.ConfigError, match="dribble"):
        kicker.MdpEnv(dribble="sideways")


def test_unknown_opponent_raises():
    with pytest.raises(ValueError, match="nobody"):
        kicker.RodEnv(opponent="nobody")


def test_missing_config_file_raises():
    with pytest.raises(kicker.ConfigError, match="cannot open"):
        kicker.RodEnv(config="/nonexistent/rod_env.json")


def test_bad_seed_raises(rod_env):
    with pytest.raises(ValueError, match="seed"):
        rod_env.reset(seed=-1)


def test_unknown_reset_option_raises(rod_env, mdp_env):
    with pytest.raises(ValueError, match="unknown options"):
        rod_env.reset(seed=1, options={"ball": 1})
    with pytest.raises(ValueError, match="unknown options"):
        mdp_env.reset(seed=1, options={"ball": 1})


def test_bad_ball_position_option_raises(rod_env):
    with pytest.raises(ValueError, match="ball_position"):
        rod_env.reset(seed=1, options={"ball_position": [0.0, 0.0]})


def test_use_after_close_raises(rod_env):
    rod_env.close()
    with pytest.raises(RuntimeError, match="closed"):
        rod_env.step(np.zeros(16))


def test_bad_render_mode_raises():
    with pytest.raises(ValueError, match="render_mode"):
        kicker.RodEnv(render_mode="human")
