"""Observations and images are numpy arrays over the C++ memory (no copy);
MdpEnv's action mask is int8 and says which actions step."""

import numpy as np
import pytest

from conftest import first_allowed


def owned_by_cpp(a):
    # the array does not own its data: a capsule holding the C++ vector does
    return not a.flags.owndata and type(a.base).__name__ == "PyCapsule"


def test_rod_env_observation_is_a_float64_array_over_the_cpp_vector(rod_env):
    obs, _ = rod_env.reset(seed=1)
    assert obs.dtype == np.float64 and obs.shape == (21,)
    assert owned_by_cpp(obs)
    obs2, *_ = rod_env.step(np.zeros(16))
    assert owned_by_cpp(obs2)
    assert not np.shares_memory(obs, obs2)  # every step has its own buffer


def test_observation_stays_valid_after_later_steps(rod_env):
    obs, _ = rod_env.reset(seed=2)
    kept = obs.copy()
    for _ in range(5):
        rod_env.step(np.zeros(16))
    np.testing.assert_array_equal(obs, kept)


def test_rod_env_render_is_an_hwc_uint8_image_over_the_cpp_buffer(rod_env):
    rod_env.reset(seed=1)
    img = rod_env.render()
    assert img.dtype == np.uint8 and img.shape == (360, 640, 3)
    assert owned_by_cpp(img)
    assert img.flags.c_contiguous


def test_render_shows_the_ball_moving(rod_env):
    rod_env.reset(seed=4, options={"ball_position": [0.0, 0.0, 0.0175], "ball_velocity": [1.0, 0.0, 0.0]})
    a = rod_env.render()
    for _ in range(10):
        rod_env.step(np.zeros(16))
    b = rod_env.render()
    assert np.abs(a.astype(int) - b.astype(int)).sum() > 0


def test_mdp_env_render_is_an_hwc_uint8_image(mdp_env):
    mdp_env.reset(seed=1)
    img = mdp_env.render()
    assert img.dtype == np.uint8 and img.shape == (360, 640, 3) and img.std() > 0


def test_action_mask_is_int8_with_one_entry_per_action(mdp_env):
    _, info = mdp_env.reset(seed=3)
    mask = info["action_mask"]
    assert mask.dtype == np.int8 and mask.shape == (mdp_env.action_space.n,)
    assert set(np.unique(mask)) <= {0, 1}
    assert mask.sum() >= 1


def test_masked_sampling_draws_only_allowed_actions(mdp_env):
    _, info = mdp_env.reset(seed=3)
    mask = info["action_mask"]
    mdp_env.action_space.seed(0)
    for _ in range(50):
        assert mask[mdp_env.action_space.sample(mask=mask)] == 1


def test_every_allowed_action_steps_and_a_disallowed_one_raises(mdp_env):
    _, info = mdp_env.reset(seed=5)
    mask = info["action_mask"]
    for a in np.flatnonzero(mask == 1):
        mdp_env.reset(seed=5)
        state, reward, terminated, truncated, _ = mdp_env.step(int(a))
        assert mdp_env.observation_space.contains(state)
    disallowed = np.flatnonzero(mask == 0)
    assert disallowed.size > 0
    mdp_env.reset(seed=5)
    with pytest.raises(ValueError, match=mdp_env.action_name(int(disallowed[0]))):
        mdp_env.step(int(disallowed[0]))


def test_mdp_step_reports_transitions_and_the_module(mdp_env):
    state, info = mdp_env.reset(seed=6)
    seen = 0
    for _ in range(30):
        state, _, terminated, truncated, info = mdp_env.step(first_allowed(info))
        assert info["module"] in ("Opponent", "KickImmediately", "DribbleKick", "Dribble")
        for t in info["transitions"]:
            assert 0 <= t.state < 149 and 0 <= t.next < 149 and t.duration >= 0
            seen += 1
        if terminated or truncated:
            break
    assert seen > 0
