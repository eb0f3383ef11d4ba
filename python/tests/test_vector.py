"""The vector env plays what N single envs with the derived seeds play,
including next-step autoreset, whatever the number of threads."""

import numpy as np
import pytest

import kicker
from conftest import first_allowed


def play_singles(make, seed, n, actions_of, steps):
    """N single envs reset and autoreset with the vector env's seeds"""
    envs = [make() for _ in range(n)]
    episodes = [0] * n
    done = [False] * n
    out = [[] for _ in range(n)]
    infos = [None] * n
    for i, e in enumerate(envs):
        obs, infos[i] = e.reset(seed=kicker.derive_seed(seed, i))
        out[i].append((np.array(obs, copy=True), 0.0, False, False))
    for k in range(steps):
        acts = actions_of(k, infos)
        for i, e in enumerate(envs):
            if done[i]:
                episodes[i] += 1
                obs, infos[i] = e.reset(seed=kicker.derive_seed(seed, i, episodes[i]))
                out[i].append((np.array(obs, copy=True), 0.0, False, False))
                done[i] = False
            else:
                obs, r, term, trunc, infos[i] = e.step(acts[i])
                out[i].append((np.array(obs, copy=True), float(r), bool(term), bool(trunc)))
                done[i] = term or trunc
    return out


def play_vector(vec, seed, actions_of, steps):
    n = vec.num_envs
    out = [[] for _ in range(n)]
    obs, infos = vec.reset(seed=seed)
    per_env = lambda infos: [{k: v[i] for k, v in infos.items() if k != "autoreset"} for i in range(n)]
    for i in range(n):
        out[i].append((np.array(obs[i], copy=True), 0.0, False, False))
    autoresets = 0
    for k in range(steps):
        obs, rew, term, trunc, infos = vec.step(np.stack(actions_of(k, per_env(infos))))
        autoresets += int(infos["autoreset"].sum())
        for i in range(n):
            out[i].append((np.array(obs[i], copy=True), float(rew[i]), bool(term[i]), bool(trunc[i])))
    return out, autoresets


def assert_same(a, b):
    assert len(a) == len(b)
    for i, (x, y) in enumerate(zip(a, b)):
        assert len(x) == len(y)
        for k, (p, q) in enumerate(zip(x, y)):
            assert np.array_equal(p[0], q[0]) and p[1:] == q[1:], f"env {i} differs at step {k}: {p} vs {q}"


@pytest.mark.parametrize("threads", [1, 2])
def test_mdp_vector_env_plays_as_single_envs_with_the_derived_seeds(threads):
    overrides = dict(episode_seconds=10.0, opponent="blocked")
    vec = kicker.VectorEnv("MdpEnv", 3, threads=threads, **overrides)
    policy = lambda k, infos: [np.int64(first_allowed(info)) for info in infos]
    got, autoresets = play_vector(vec, 17, policy, 25)
    want = play_singles(lambda: kicker.MdpEnv(**overrides), 17, 3, policy, 25)
    assert_same(got, want)
    assert autoresets > 0  # the comparison covered next-step autoresets


@pytest.mark.parametrize("threads", [1, 2])
def test_rod_vector_env_plays_as_single_envs_with_the_derived_seeds(threads):
    overrides = dict(episode_seconds=0.3)
    vec = kicker.VectorEnv("RodEnv", 2, threads=threads, **overrides)
    rng = np.random.default_rng(1)
    low, high = vec.single_action_space.low, vec.single_action_space.high
    acts = [[low + rng.random(16) * (high - low) for _ in range(2)] for _ in range(40)]
    policy = lambda k, infos: acts[k]
    got, autoresets = play_vector(vec, 3, policy, 40)
    want = play_singles(lambda: kicker.RodEnv(**overrides), 3, 2, policy, 40)
    assert_same(got, want)
    assert autoresets >= 2  # episodes of at most 15 steps: every env autoreset at least once


def test_vector_env_spaces_are_batched():
    vec = kicker.VectorEnv("RodEnv", 3)
    assert vec.observation_space.shape == (3, 21) and vec.action_space.shape == (3, 16)
    assert vec.single_action_space.shape == (16,)
    assert vec.metadata["autoreset_mode"] is not None
    obs, infos = vec.reset(seed=1)
    assert obs.shape == (3, 21) and obs.dtype == np.float64
    obs, rew, term, trunc, infos = vec.step(vec.action_space.sample())
    assert rew.shape == (3,) and term.dtype == bool and infos["autoreset"].shape == (3,)
    mvec = kicker.VectorEnv("MdpEnv", 2, episode_seconds=10.0)
    obs, infos = mvec.reset(seed=1)
    assert obs.shape == (2,) and infos["action_mask"].shape == (2, mvec.single_action_space.n)
    assert infos["action_mask"].dtype == np.int8


def test_vector_env_rejects_bad_actions():
    vec = kicker.VectorEnv("RodEnv", 2)
    vec.reset(seed=1)
    with pytest.raises(ValueError, match=r"shape \(2, 16\)"):
        vec.step(np.zeros((3, 16)))
    mvec = kicker.VectorEnv("MdpEnv", 2, episode_seconds=10.0)
    _, infos = mvec.reset(seed=1)
    with pytest.raises(ValueError, match="out of range"):
        mvec.step(np.array([0, 10_000]))
    bad = np.array([int(np.flatnonzero(m == 0)[0]) for m in infos["action_mask"]])
    with pytest.raises(ValueError):
        mvec.step(bad)
    with pytest.raises(ValueError, match="unknown env"):
        kicker.VectorEnv("Pong", 2)
