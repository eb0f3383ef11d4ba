"""Kicker for Python: the StarKick table-soccer simulator's environments
with Gymnasium's API, a vector env over the C++ thread pool, and the
thesis's ADP agent.

    import kicker
    env = kicker.MdpEnv(opponent="blocked")
    obs, info = env.reset(seed=7)
    obs, reward, terminated, truncated, info = env.step(int(info["action_mask"].argmax()))

Built for Debian's /usr/bin/python3 (see docs/python.md). When gymnasium is
importable, the envs subclass gymnasium.Env and gymnasium.make("Kicker/RodEnv-v0")
and gymnasium.make("Kicker/MdpEnv-v0") work.
"""

from ._config import configs_dir, data_dir
from ._kicker import ConfigError, Transition, VideoWriter
from .adp import AdpAgent
from .envs import MdpEnv, RodEnv
from .vector import VectorEnv, derive_seed

__all__ = [
    "RodEnv",
    "MdpEnv",
    "VectorEnv",
    "AdpAgent",
    "ConfigError",
    "Transition",
    "VideoWriter",
    "derive_seed",
    "data_dir",
    "configs_dir",
    "GYMNASIUM",
]

try:
    import gymnasium as _gym
except ImportError:
    _gym = None

GYMNASIUM = _gym is not None  # the envs are gymnasium.Env subclasses

if _gym is not None:
    for _id, _entry in (("Kicker/RodEnv-v0", "kicker.envs:RodEnv"), ("Kicker/MdpEnv-v0", "kicker.envs:MdpEnv")):
        if _id not in _gym.registry:
            _gym.register(id=_id, entry_point=_entry)
