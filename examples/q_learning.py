#!/usr/bin/python3
"""Tabular Q-learning on MdpEnv, against the thesis's ADP agent on the same env.

A Q-table over the 149 MDP states and the env's actions, epsilon-greedy
among the actions the mask allows, learning from every step (the reward of
a step is the env's: +1 a goal scored, -1 conceded, a small cost per state
entered). After training, both the Q-learner and an ADP agent trained for
the same number of games play evaluation games with their policies fixed.
A few minutes with the defaults.

  PYTHONPATH=build/python /usr/bin/python3 examples/q_learning.py [--games 30] [--eval 10]
"""

import argparse
import time

import numpy as np

import kicker


def greedy(q, state, mask):
    allowed = np.flatnonzero(mask == 1)
    return int(allowed[np.argmax(q[state, allowed])])


def play(env, choose, learn, games, seed):
    """games played; learn(s, a, r, s2, mask2, done) after every step"""
    goals_for = goals_against = 0
    for g in range(games):
        s, info = env.reset(seed=seed + g)
        while True:
            a = choose(s, info["action_mask"])
            s2, r, terminated, truncated, info = env.step(a)
            learn(s, a, r, s2, info["action_mask"], terminated)
            s = s2
            if terminated or truncated:
                break
        goals_for += info["goals_for"]
        goals_against += info["goals_against"]
    return goals_for, goals_against


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--games", type=int, default=30, help="training games")
    ap.add_argument("--eval", type=int, default=10, help="evaluation games")
    ap.add_argument("--opponent", default="blocked")
    ap.add_argument("--episode-seconds", type=float, default=120.0)
    ap.add_argument("--alpha", type=float, default=0.2)
    ap.add_argument("--gamma", type=float, default=0.95)
    ap.add_argument("--epsilon", type=float, default=0.2)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()

    env = kicker.MdpEnv(opponent=a.opponent, episode_seconds=a.episode_seconds)
    rng = np.random.default_rng(a.seed)
    q = np.zeros((env.observation_space.n, env.action_space.n))

    def explore(s, mask):
        if rng.random() < a.epsilon:
            return int(rng.choice(np.flatnonzero(mask == 1)))
        return greedy(q, s, mask)

    def learn(s, act, r, s2, mask2, done):
        target = r if done else r + a.gamma * q[s2, np.flatnonzero(mask2 == 1)].max()
        q[s, act] += a.alpha * (target - q[s, act])

    t0 = time.time()
    gf, ga = play(env, explore, learn, a.games, a.seed)
    print(f"Q-learning: {a.games} training games in {time.time() - t0:.0f} s ({gf} goals for, {ga} against)")

    t0 = time.time()
    adp = kicker.AdpAgent(env, seed=a.seed)
    stats = adp.train(env, games=a.games, seed=a.seed)
    print(f"ADP agent:  {a.games} training games in {time.time() - t0:.0f} s "
          f"({stats['goals_for']} goals for, {stats['goals_against']} against)")

    eval_seed = a.seed + 10_000
    gf, ga = play(env, lambda s, m: greedy(q, s, m), lambda *args: None, a.eval, eval_seed)
    print(f"evaluation, {a.eval} games each, policies fixed:")
    print(f"  Q-learning  {gf:3d} goals for, {ga:3d} against")
    ev = adp.evaluate(env, games=a.eval, seed=eval_seed)
    print(f"  ADP agent   {ev['goals_for']:3d} goals for, {ev['goals_against']:3d} against")


if __name__ == "__main__":
    main()
