"""The thesis's ADP agent from Python (agents/adp): a new agent for an
MdpEnv or one loaded from a table file; it trains and evaluates on an
MdpEnv in C++, saves its table, and chooses for an MdpEnv stepped from
Python, so that a Python agent and the thesis's agent play the same env.

    env = kicker.MdpEnv(opponent="blocked")
    agent = kicker.AdpAgent(env, seed=1)
    agent.train(env, games=20)                 # learns while it plays
    print(agent.evaluate(env, games=10))       # its policy fixed
    agent.save("blocked.table")
    agent = kicker.AdpAgent.load("blocked.table")
    obs, info = env.reset(seed=3)
    action = agent.act(obs, info)               # choose(obs, info["action_mask"])
"""

from . import _config, _kicker


class AdpAgent:
    """AdpAgent(env, config=None, seed=0): a new, untrained agent for env
    (its dribble form and rewards), configured by config (default
    configs/adp.json)."""

    def __init__(self, env, config=None, seed=0, _core=None):
        if _core is not None:
            self._agent = _core
            return
        path = _config.config_file(config, "adp.json")
        self._agent = _kicker.AdpAgent(env.core, str(path), int(seed))

    @classmethod
    def load(cls, file, seed=0):
        """the agent of a table file (kicker train writes them); a malformed
        file raises kicker.ConfigError naming the file and line"""
        return cls(None, _core=_kicker.AdpAgent.load(str(file), int(seed)))

    def save(self, file, info=None):
        """writes the table file (atomically); info: provenance key → value"""
        self._agent.save(str(file), {str(k): str(v) for k, v in (info or {}).items()})

    def choose(self, state, action_mask):
        """the agent's action at a decision point (mask: int8, 1 = allowed)"""
        return self._agent.choose(int(state), action_mask)

    def act(self, obs, info):
        return self._agent.choose(int(obs), info["action_mask"])

    def observe(self, transitions):
        """counts the transitions of a step (info["transitions"])"""
        for t in transitions:
            self._agent.observe(t)

    def train(self, env, games, seed=1):
        """plays `games` games on env, learning; returns their totals"""
        return self._agent.train(env.core, int(games), int(seed))

    def evaluate(self, env, games, seed=1):
        """plays `games` games with the policy fixed (the agent is not changed)"""
        return self._agent.evaluate(env.core, int(games), int(seed))

    def iterate_offline(self):
        self._agent.iterate_offline()

    def set_learning(self, on):
        self._agent.set_learning(bool(on))

    def policy(self, state):
        """the policy's action in state (None for goal states)"""
        return self._agent.policy(int(state))

    def utility(self, state):
        return self._agent.utility(int(state))

    @property
    def dribble(self):
        return self._agent.dribble

    @property
    def transitions(self):
        """transitions counted"""
        return self._agent.transitions
