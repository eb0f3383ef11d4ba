"""An env checker for the tests: what Gymnasium's check_env checks, written
here because gymnasium is not a dependency. Each check raises
AssertionError saying what is wrong."""

import numpy as np


def is_box(space):
    return all(hasattr(space, a) for a in ("low", "high", "shape", "dtype", "sample", "contains"))


def is_discrete(space):
    return all(hasattr(space, a) for a in ("n", "start", "shape", "dtype", "sample", "contains"))


def check_space(space, name):
    assert is_box(space) or is_discrete(space), f"{name} is neither a Box nor a Discrete: {space!r}"
    if is_box(space):
        assert space.low.shape == space.shape and space.high.shape == space.shape, f"{name}: bounds' shape"
        assert space.low.dtype == space.dtype and space.high.dtype == space.dtype, f"{name}: bounds' dtype"
        assert np.all(space.low <= space.high), f"{name}: low exceeds high"
    else:
        assert int(space.n) > 0, f"{name}: n must be positive"
    # seeded sampling is reproducible and samples are contained
    space.seed(3)
    a = [space.sample() for _ in range(5)]
    space.seed(3)
    b = [space.sample() for _ in range(5)]
    for x, y in zip(a, b):
        assert np.array_equal(x, y), f"{name}: seed() does not make sample() reproducible"
        assert space.contains(x), f"{name}: sample {x!r} not contained"


def check_obs(obs, space, where):
    if is_box(space):
        assert isinstance(obs, np.ndarray), f"{where}: observation is a {type(obs).__name__}, not an ndarray"
        assert obs.dtype == space.dtype, f"{where}: observation dtype {obs.dtype}, space {space.dtype}"
        assert obs.shape == space.shape, f"{where}: observation shape {obs.shape}, space {space.shape}"
    assert space.contains(obs), f"{where}: observation {obs!r} is not in the observation space"


def check_reset(env, seed):
    out = env.reset(seed=seed)
    assert isinstance(out, tuple) and len(out) == 2, "reset() must return (obs, info)"
    obs, info = out
    check_obs(obs, env.observation_space, "reset()")
    assert isinstance(info, dict), "reset()'s info is not a dict"
    return obs, info


def check_step(env, action):
    out = env.step(action)
    assert isinstance(out, tuple) and len(out) == 5, "step() must return (obs, reward, terminated, truncated, info)"
    obs, reward, terminated, truncated, info = out
    check_obs(obs, env.observation_space, "step()")
    assert isinstance(reward, (float, int, np.floating, np.integer)), f"reward is a {type(reward).__name__}"
    assert np.isfinite(reward), "reward is not finite"
    assert isinstance(terminated, (bool, np.bool_)), f"terminated is a {type(terminated).__name__}"
    assert isinstance(truncated, (bool, np.bool_)), f"truncated is a {type(truncated).__name__}"
    assert isinstance(info, dict), "step()'s info is not a dict"
    return out


def rollout(env, seed, policy, steps):
    """observations and rewards of up to `steps` steps from reset(seed)"""
    obs, info = env.reset(seed=seed)
    trace = [np.array(obs, copy=True)]
    for _ in range(steps):
        obs, reward, terminated, truncated, info = env.step(policy(obs, info))
        trace.append((np.array(obs, copy=True), float(reward), bool(terminated), bool(truncated)))
        if terminated or truncated:
            break
    return trace


def same_trace(a, b):
    if len(a) != len(b):
        return False
    for x, y in zip(a, b):
        if isinstance(x, tuple):
            if not (np.array_equal(x[0], y[0]) and x[1:] == y[1:]):
                return False
        elif not np.array_equal(x, y):
            return False
    return True


def check_env(env, policy, steps=20):
    """the checks of Gymnasium's check_env, on `env` played by `policy(obs, info)`"""
    check_space(env.observation_space, "observation_space")
    check_space(env.action_space, "action_space")
    assert "render_fps" in env.metadata and env.metadata["render_fps"] > 0, "metadata lacks render_fps"
    assert isinstance(env.np_random, np.random.Generator), "np_random is not a numpy Generator"

    obs, info = check_reset(env, seed=11)
    for _ in range(3):
        obs, _, terminated, truncated, info = check_step(env, policy(obs, info))
        if terminated or truncated:
            obs, info = check_reset(env, seed=12)

    # seeding: the same seed gives the same episode, another seed another one
    a = rollout(env, 21, policy, steps)
    b = rollout(env, 21, policy, steps)
    assert same_trace(a, b), "reset(seed=21) twice gave different episodes"
    c = rollout(env, 22, policy, steps)
    assert not same_trace(a, c), "seeds 21 and 22 gave the same episode"
    # reset() without a seed after a seeded one continues deterministically
    env.reset(seed=5)
    d = rollout(env, None, policy, steps)
    env.reset(seed=5)
    e = rollout(env, None, policy, steps)
    assert same_trace(d, e), "reset() after reset(seed=5) is not reproducible"
    # np_random follows the seed
    env.reset(seed=9)
    x = env.np_random.integers(1 << 30)
    env.reset(seed=9)
    assert env.np_random.integers(1 << 30) == x, "np_random is not seeded by reset(seed)"
    # options=None and {} are accepted
    check_obs(env.reset(seed=1, options=None)[0], env.observation_space, "reset(options=None)")
    check_obs(env.reset(seed=1, options={})[0], env.observation_space, "reset(options={})")

    # render
    if env.render_mode == "rgb_array":
        img = env.render()
        assert isinstance(img, np.ndarray) and img.dtype == np.uint8, "render() must give a uint8 array"
        assert img.ndim == 3 and img.shape[2] == 3, f"render() shape {img.shape} is not (H, W, 3)"
        assert img.std() > 0, "render() gave a blank image"

    # close twice
    env.close()
    env.close()
