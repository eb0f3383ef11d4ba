#!/usr/bin/python3
"""A random agent on MdpEnv: uniformly random among the actions the mask
allows, against the Blocked opponent, for a few games.

  PYTHONPATH=build/python /usr/bin/python3 examples/random_agent.py [--games 5]
"""

import argparse

import kicker


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--games", type=int, default=5)
    ap.add_argument("--opponent", default="blocked")
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()

    env = kicker.MdpEnv(opponent=a.opponent)
    env.action_space.seed(a.seed)
    goals_for = goals_against = decisions = 0
    for game in range(a.games):
        obs, info = env.reset(seed=a.seed + game)
        while True:
            action = env.action_space.sample(mask=info["action_mask"])
            obs, reward, terminated, truncated, info = env.step(action)
            decisions += 1
            if terminated or truncated:
                break
        goals_for += info["goals_for"]
        goals_against += info["goals_against"]
        print(f"game {game + 1}: {'scored' if info['goals_for'] else 'conceded' if info['goals_against'] else 'time limit'}"
              f" after {info['sim_seconds']:.0f} s, last state {env.state_name(obs)}")
    print(f"{a.games} games, {decisions} decisions: {goals_for} goals for, {goals_against} against")


if __name__ == "__main__":
    main()
