"""The examples run (short settings) and do what they say."""

import os
import subprocess
import sys
from pathlib import Path

import kicker

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def run(script, *args, cwd):
    env = dict(os.environ, PYTHONPATH=str(Path(kicker.__file__).resolve().parents[1]))  # the kicker under test
    out = subprocess.run([sys.executable, str(EXAMPLES / script), *args], cwd=cwd, env=env,
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    return out.stdout


def test_random_agent_plays_its_games(tmp_path):
    out = run("random_agent.py", "--games", "2", cwd=tmp_path)
    assert "2 games" in out


def test_q_learning_trains_and_compares_with_the_adp_agent(tmp_path):
    out = run("q_learning.py", "--games", "2", "--eval", "1", "--episode-seconds", "20", cwd=tmp_path)
    assert "Q-learning:" in out and "ADP agent:" in out and "evaluation" in out


def test_rod_video_writes_a_video(tmp_path):
    out = run("rod_video.py", "--seconds", "0.4", "--out", "v.mp4", cwd=tmp_path)
    assert "20 frames" in out
    assert (tmp_path / "v.mp4").stat().st_size > 1000
