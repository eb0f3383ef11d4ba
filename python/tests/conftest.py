"""Shared fixtures: short episodes, so that the suite runs in about a minute.
Run with: PYTHONPATH=build/python /usr/bin/python3 -m pytest python/tests"""

import pytest

import kicker


@pytest.fixture
def rod_env():
    env = kicker.RodEnv(render_mode="rgb_array", episode_seconds=2.0)
    yield env
    env.close()


@pytest.fixture
def mdp_env():
    env = kicker.MdpEnv(render_mode="rgb_array", episode_seconds=20.0, opponent="blocked")
    yield env
    env.close()


def first_allowed(info):
    """the lowest action id the mask allows (a deterministic policy)"""
    return int(info["action_mask"].argmax())
