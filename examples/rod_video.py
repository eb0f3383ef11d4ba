#!/usr/bin/python3
"""A RodEnv loop that films the table: the robot's rods follow the ball
with a simple Python controller (each rod slides its nearest figure to the
ball's y and swings its feet forward when the ball is at the rod), the
Blocked opponent plays, and every frame goes to a video.

  PYTHONPATH=build/python /usr/bin/python3 examples/rod_video.py [--seconds 10] [--out rod_env.mp4]
"""

import argparse
import json

import numpy as np

import kicker


def controller(obs, rods):
    """16 actions from the robot's observation (ball x, y at obs[1:3]): per
    rod, slide target (normalised to its travel), angle target, speed and
    torque scale"""
    ball_x, ball_y = obs[1], obs[2]
    action = np.zeros(16)
    for i, rod in enumerate(rods):
        offsets = (np.arange(rod["figures"]) - (rod["figures"] - 1) / 2) * rod["spacing"]
        slides = np.clip(ball_y - offsets, -rod["travel"], rod["travel"])
        best = np.argmin(np.abs(slides + offsets - ball_y))
        action[4 * i + 0] = slides[best] / rod["travel"] if rod["travel"] > 0 else 0.0
        action[4 * i + 1] = 1.2 if abs(ball_x - rod["x"]) < 0.02 else 0.0
        action[4 * i + 2] = 1.0
        action[4 * i + 3] = 1.0
    return action


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--out", default="rod_env.mp4")
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()

    env = kicker.RodEnv(render_mode="rgb_array", opponent="blocked")
    # the robot's rods (x, figures, spacing, travel in m) from the table config
    with open(kicker.configs_dir() / "table.json") as f:
        table = json.load(f)["rods"]
    rods = [table[name] for name in ("goalkeeper", "defender", "midfield", "attacker")]

    fps = env.metadata["render_fps"]
    obs, info = env.reset(seed=a.seed)
    frame = env.render()
    goals = 0
    with kicker.VideoWriter(a.out, fps, frame.shape[1], frame.shape[0]) as video:
        for _ in range(int(a.seconds * fps)):
            obs, reward, terminated, truncated, info = env.step(controller(obs, rods))
            video.write(env.render())
            if terminated or truncated:
                goals += terminated
                obs, info = env.reset()
        frames = video.frames
    print(f"{a.out}: {frames} frames ({frames / fps:.1f} s), {goals} goals")


if __name__ == "__main__":
    main()
