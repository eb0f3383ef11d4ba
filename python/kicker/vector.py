"""VectorEnv: N RodEnvs or MdpEnvs stepped together on the C++ thread pool,
with Gymnasium's vector API (batched arrays, next-step autoreset). The GIL
is released while the envs step, so the pool's threads run in parallel.

    envs = kicker.VectorEnv("MdpEnv", 4, opponent="blocked")
    obs, infos = envs.reset(seed=1)       # obs: (4,) int64
    obs, rewards, terminated, truncated, infos = envs.step(actions)

Env i is reset with kicker.derive_seed(seed, i) and its k-th following
episode with derive_seed(seed, i, k): a single env reset with that seed
plays the same episode. Next-step autoreset: the step after env i's episode
ended ignores its action, resets it and returns the reset observation with
reward 0 (infos["autoreset"][i] is True).
"""

import os

import numpy as np

from . import _config, _kicker, envs as _envs

try:
    import gymnasium as _gym

    _VectorBase = _gym.vector.VectorEnv
    try:
        _NEXT_STEP = _gym.vector.AutoresetMode.NEXT_STEP
    except AttributeError:
        _NEXT_STEP = "NextStep"
except ImportError:
    _gym = None
    _VectorBase = object
    _NEXT_STEP = "NextStep"

_spaces = _envs._spaces
_NAMES = {"RodEnv": "RodEnv", "Kicker/RodEnv-v0": "RodEnv", "MdpEnv": "MdpEnv", "Kicker/MdpEnv-v0": "MdpEnv"}


class VectorEnv(_VectorBase):
    """VectorEnv(name, num_envs, config=None, threads=None, opponent=None,
    **overrides): name "RodEnv" or "MdpEnv" (or their Gymnasium ids);
    threads defaults to min(num_envs, cores); config, opponent and the
    overrides as for the single env (MdpEnv's opponent is a config key)."""

    def __init__(self, name, num_envs, config=None, threads=None, opponent=None, **overrides):
        if name not in _NAMES:
            raise ValueError(f"VectorEnv: unknown env {name!r} (known: {', '.join(_NAMES)})")
        if int(num_envs) < 1:
            raise ValueError(f"VectorEnv: num_envs = {num_envs} must be at least 1")
        self.name = _NAMES[name]
        self.num_envs = int(num_envs)
        threads = int(threads) if threads is not None else min(self.num_envs, os.cpu_count() or 1)
        if threads < 1:
            raise ValueError(f"VectorEnv: threads = {threads} must be at least 1")
        self.threads = threads
        if self.name == "RodEnv":
            single = _envs.RodEnv(config, opponent=opponent, **overrides)
            path = _config.config_file(config, "rod_env.json")
            with _config.overridden(path, overrides) as p:
                self._env = _kicker.RodVectorEnv(p, self.num_envs, threads, opponent or "", str(_config.configs_dir()))
        else:
            if opponent is not None:
                overrides = dict(overrides, opponent=opponent)
            single = _envs.MdpEnv(config, **overrides)
            path = _config.config_file(config, "mdp_env.json")
            with _config.overridden(path, overrides) as p:
                self._env = _kicker.MdpVectorEnv(p, self.num_envs, threads)
        self.single_observation_space = single.observation_space
        self.single_action_space = single.action_space
        self.metadata = dict(single.metadata, autoreset_mode=_NEXT_STEP)
        self.render_mode = None
        single.close()
        n = self.num_envs
        if self.name == "RodEnv":
            so, sa = self.single_observation_space, self.single_action_space
            self.observation_space = _spaces.Box(np.tile(so.low, (n, 1)), np.tile(so.high, (n, 1)), dtype=np.float64)
            self.action_space = _spaces.Box(np.tile(sa.low, (n, 1)), np.tile(sa.high, (n, 1)), dtype=np.float64)
        else:
            self.observation_space = _spaces.MultiDiscrete(np.full(n, self.single_observation_space.n))
            self.action_space = _spaces.MultiDiscrete(np.full(n, self.single_action_space.n))
        self._np_random = None
        self.closed = False

    @property
    def np_random(self):
        if self._np_random is None:
            self._np_random = np.random.default_rng()
        return self._np_random

    @np_random.setter
    def np_random(self, value):
        self._np_random = value

    def reset(self, *, seed=None, options=None):
        """-> (obs, infos), obs batched (num_envs first); env i seeded with derive_seed(seed, i)"""
        if options:
            raise ValueError(f"VectorEnv.reset: unknown options {sorted(options)} (the vector env takes none)")
        if seed is None:
            seed = int(self.np_random.integers(0, 2**63))
        else:
            seed = _envs._check_seed(seed)
            self._np_random = np.random.default_rng(seed)
        return self._env.reset(seed)

    def step(self, actions):
        """-> (obs, rewards, terminations, truncations, infos), all batched"""
        return self._env.step(actions)

    def close(self, **kwargs):
        self._env = _envs._Closed("VectorEnv")
        self.closed = True

    @property
    def unwrapped(self):
        return self

    def __repr__(self):
        return f"<VectorEnv {self.name} x{self.num_envs}>"


def derive_seed(seed, index, episode=0):
    """the seed of env `index`'s episode `episode` after reset(seed=seed)"""
    return _kicker.derive_seed(seed, index, episode)
