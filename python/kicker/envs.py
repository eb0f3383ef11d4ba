"""RodEnv and MdpEnv with Gymnasium's API, over the C++ environments.

    env = kicker.MdpEnv(opponent="blocked")
    obs, info = env.reset(seed=7)
    obs, reward, terminated, truncated, info = env.step(action)

When the gymnasium package is importable they subclass gymnasium.Env and
their spaces are gymnasium.spaces; without it they behave the same with
kicker.spaces. Observations and images are numpy arrays over the memory the
C++ side filled (no copy).
"""

import json
import warnings

import numpy as np

from . import _config, _kicker

try:
    import gymnasium as _gym
    from gymnasium import spaces as _spaces

    _Env = _gym.Env
except ImportError:
    _gym = None
    from . import spaces as _spaces

    _Env = object

ConfigError = _kicker.ConfigError
_MAX_SEED = 2**64


def _check_seed(seed):
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= int(seed) < _MAX_SEED:
        raise ValueError(f"seed must be an integer in [0, 2**64), got {seed!r}")
    return int(seed)


class _Closed:
    """stands in for the C++ env after close(): every use is an error"""

    def __init__(self, name):
        self._name = name

    def __getattr__(self, attr):
        raise RuntimeError(f"{self._name} is closed")


class _KickerEnv(_Env):
    """What RodEnv and MdpEnv share: seeding, render mode, close()."""

    _name = ""
    # render_fps is added per env from its control period (configs/sim.json)
    metadata = {"render_modes": ["rgb_array"]}

    def _init_common(self, render_mode, control_period):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"{self._name}: render_mode must be None or 'rgb_array', got {render_mode!r}")
        self.render_mode = render_mode
        self.metadata = {"render_modes": ["rgb_array"], "render_fps": int(round(1.0 / control_period))}
        self._np_random = None
        self._np_random_seed = None

    @property
    def np_random(self):
        """the env's numpy Generator: seeded by reset(seed=...); the seeds of
        resets without one are drawn from it"""
        if self._np_random is None:
            self._np_random = np.random.default_rng()
        return self._np_random

    @np_random.setter
    def np_random(self, value):
        self._np_random = value

    def _episode_seed(self, seed):
        # a given seed is the C++ env's seed itself (the same episode as
        # kicker::RodEnv/MdpEnv reset(seed)); without one, the next seed of np_random
        if seed is not None:
            seed = _check_seed(seed)
            self._np_random = np.random.default_rng(seed)
            self._np_random_seed = seed
            return seed
        return int(self.np_random.integers(0, 2**63))

    def render(self):
        """an (H, W, 3) uint8 RGB image of the table (render_mode="rgb_array")"""
        if self.render_mode is None:
            warnings.warn(f"{self._name}.render() without render_mode: pass render_mode='rgb_array'", stacklevel=2)
            return None
        return self._env.render()

    def close(self):
        """frees the simulator; closing twice is allowed"""
        self._env = _Closed(self._name)

    @property
    def unwrapped(self):
        return self

    def __repr__(self):
        return f"<{self._name}>"


class RodEnv(_KickerEnv):
    """The robot's four rods at the 50 Hz control rate (env/gym/rod_env.h).

    RodEnv(config=None, render_mode=None, opponent=None, **overrides):
    config is a RodEnv config file (default configs/rod_env.json), overrides
    change its keys (kicker._config), opponent names a scripted opponent of
    env/opponents' registry (clear, centered, blocked, dynamic, tracker;
    default: the opponent's rods held still and centred).

    action: 16 float64 (per rod: slide target in [-1, 1], angle target in
    [-pi, pi], speed scale and torque scale in [0, 1]); observation: 21
    float64 (43 with privileged=True). reset options: ball_position,
    ball_velocity (3 values each, m and m/s).
    """

    _name = "RodEnv"

    def __init__(self, config=None, render_mode=None, opponent=None, **overrides):
        path = _config.config_file(config, "rod_env.json")
        with _config.overridden(path, overrides) as p:
            self._env = _kicker.RodEnv(p, opponent or "", str(_config.configs_dir()), 0)
        self._init_common(render_mode, self._env.control_period)
        self.opponent = opponent
        self.observation_space = _spaces.Box(
            self._env.observation_low, self._env.observation_high, dtype=np.float64
        )
        self.action_space = _spaces.Box(self._env.action_low, self._env.action_high, dtype=np.float64)

    def reset(self, *, seed=None, options=None):
        """-> (obs, info); the same seed gives the same episode"""
        s = self._episode_seed(seed)
        opts = dict(options or {})
        position = opts.pop("ball_position", None)
        velocity = opts.pop("ball_velocity", None)
        if opts:
            raise ValueError(f"RodEnv.reset: unknown options {sorted(opts)} (known: ball_position, ball_velocity)")
        return self._env.reset(s, position, velocity)

    def step(self, action):
        """-> (obs, reward, terminated, truncated, info); NaN or a wrong shape raises ValueError"""
        return self._env.step(action)


class MdpEnv(_KickerEnv):
    """The MDP of thesis chapter 5: one step is one decision (env/gym/mdp_env.h).

    MdpEnv(config=None, render_mode=None, **overrides): config is an MdpEnv
    config file (default configs/mdp_env.json); overrides change its keys,
    e.g. opponent="blocked", dribble="single", serve={"mode":
    "pass_to_attacker"}, episode_seconds=60.

    observation: the MDP state id (Discrete(149)); action: an MDP action id
    (Discrete(num_actions)); info["action_mask"]: int8, 1 where the action
    applies at this decision point (Gymnasium's masked-action convention; an
    action it does not allow raises ValueError); info["transitions"]: the
    module transitions (kicker.Transition) the step passed through.
    """

    _name = "MdpEnv"

    def __init__(self, config=None, render_mode=None, **overrides):
        path = _config.config_file(config, "mdp_env.json")
        with open(_config.configs_dir() / "python.json") as f:
            view = json.load(f)["mdp_env_render"]
        with _config.overridden(path, overrides) as p:
            self._env = _kicker.MdpEnv(p, view["camera"], int(view["width"]), int(view["height"]))
        self._init_common(render_mode, self._env.control_period)
        self.observation_space = _spaces.Discrete(self._env.num_states)
        self.action_space = _spaces.Discrete(self._env.num_actions)
        self.opponent = self._env.opponent
        self.dribble = self._env.dribble

    def reset(self, *, seed=None, options=None):
        """-> (state, info); the same seed gives the same episode"""
        s = self._episode_seed(seed)
        if options:
            raise ValueError(f"MdpEnv.reset: unknown options {sorted(options)} (MdpEnv takes none)")
        return self._env.reset(s)

    def step(self, action):
        """-> (state, reward, terminated, truncated, info)"""
        return self._env.step(action)

    def state_name(self, state):
        return self._env.state_name(int(state))

    def action_name(self, action):
        return self._env.action_name(int(action))

    @property
    def core(self):
        """the C++ env (for kicker.AdpAgent)"""
        return self._env
