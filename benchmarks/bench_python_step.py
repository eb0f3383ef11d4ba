#!/usr/bin/python3
"""The cost of a step from Python, against the same step in C++, and the
vector env's speed-up over one env. Everything in one run, alternating the
loops round by round so that load from other processes hits both alike;
the figures are the medians over the rounds.

  PYTHONPATH=build/python /usr/bin/python3 benchmarks/bench_python_step.py [--rounds 5] [--mdp-rounds 15] [--quick]
      [--vector-only] [--vector-envs 2,8] [--core-ceiling]

Prints, for RodEnv and MdpEnv, the time of a step in a C++ loop and in a
Python loop (the same env, the same seeds, the same actions: reset with
seed + episode, step until the episode ends) and the overhead
(Python / C++ - 1; targets 15 % and 5 %), on the stepping thread's CPU time
(which other processes' load does not inflate) and on wall-clock time;
then env-steps per second (wall-clock) of one env in a Python loop and of
kicker.VectorEnv with N envs (--vector-envs, default 2 and 8) on a thread
per core (target: 1.8x on two cores), which needs idle cores to mean anything, the cores each loop got (its process's CPU
time over the wall time: 2 when both threads ran throughout) and the CPU
time per env-step of each (equal when the pool costs nothing).
--core-ceiling first measures what the cores themselves give: one env's
loop pinned to each core alone, then one on every core at once (no
program's N threads can beat the sum of those together).
"""

import argparse
import os
import statistics
import time

import numpy as np

import kicker
from kicker import _kicker


def clocks():
    return time.perf_counter(), time.thread_time()


def since(t0):
    w, c = clocks()
    return w - t0[0], c - t0[1]


def python_rod_steps(env, action, steps, seed):
    t0 = clocks()
    episode = 0
    env.reset(seed=seed)
    for _ in range(steps):
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            episode += 1
            env.reset(seed=seed + episode)
    return since(t0)


def python_mdp_steps(env, steps, seed):
    t0 = clocks()
    episode = 0
    _, info = env.reset(seed=seed)
    for _ in range(steps):
        _, _, terminated, truncated, info = env.step(int(info["action_mask"].argmax()))
        if terminated or truncated:
            episode += 1
            _, info = env.reset(seed=seed + episode)
    return since(t0)


def vector_steps(vec, steps, seed, actions_of):
    """(wall seconds, cores used: the process's CPU time over the wall time)"""
    t0, c0 = time.perf_counter(), time.process_time()
    _, infos = vec.reset(seed=seed)
    for _ in range(steps):
        _, _, _, _, infos = vec.step(actions_of(infos))
    wall = time.perf_counter() - t0
    return wall, (time.process_time() - c0) / wall


def single_steps_for_vector(env, n, steps, seed, action_of):
    """(wall seconds, cores used) of one env in a Python loop playing, one
    after the other, what the vector env's n envs play (the same seeds,
    next-step autoreset): the same work"""
    t0, c0 = time.perf_counter(), time.process_time()
    for i in range(n):
        episode = 0
        _, info = env.reset(seed=kicker.derive_seed(seed, i))
        done = False
        for _ in range(steps):
            if done:
                episode += 1
                _, info = env.reset(seed=kicker.derive_seed(seed, i, episode))
                done = False
            else:
                _, _, terminated, truncated, info = env.step(action_of(info))
                done = terminated or truncated
    wall = time.perf_counter() - t0
    return wall, (time.process_time() - c0) / wall


def _pinned_rate(core, seconds, action, out):
    """RodEnv steps per second of one env's loop pinned to `core`, into out[core]"""
    os.sched_setaffinity(0, {core})
    env = kicker.RodEnv()
    env.reset(seed=1)
    t0, n = time.perf_counter(), 0
    while time.perf_counter() - t0 < seconds:
        _, _, terminated, truncated, _ = env.step(action)
        n += 1
        if terminated or truncated:
            env.reset(seed=n)
    out[core] = n / (time.perf_counter() - t0)


def core_ceiling(action, seconds=6.0):
    """what the machine's cores give: one env's loop pinned to each core
    alone, then one process per core at once; the ceiling of any N threads
    is the sum of the rates together over the best rate alone"""
    import multiprocessing as mp
    cores = sorted(os.sched_getaffinity(0))
    alone = {}
    for c in cores:
        with mp.Manager() as m:
            out = m.dict()
            p = mp.Process(target=_pinned_rate, args=(c, seconds, action, out))
            p.start()
            p.join()
            alone[c] = out[c]
    with mp.Manager() as m:
        out = m.dict()
        ps = [mp.Process(target=_pinned_rate, args=(c, seconds, action, out)) for c in cores]
        for p in ps:
            p.start()
        for p in ps:
            p.join()
        together = dict(out)
    ceiling = sum(together.values()) / max(alone.values())
    print("cores: one RodEnv loop pinned to each core, steps/s alone / all cores at once: " +
          ", ".join(f"core {c} {alone[c]:.0f} / {together[c]:.0f}" for c in cores) +
          f"; the ceiling of {len(cores)} threads: {ceiling:.2f}x the fastest core alone")


def overhead(name, rounds, cpp, py, steps):
    """medians over alternating rounds: per-step CPU and wall time, ratios"""
    rows = []
    for _ in range(rounds):
        (cw, cc), (pw, pc) = cpp(), py()
        rows.append((cc / steps, pc / steps, pc / cc, pw / cw))
    med = [statistics.median(r[k] for r in rows) for k in range(4)]
    print(f"{name}: C++ step {med[0] * 1e6:8.1f} us CPU   Python step {med[1] * 1e6:8.1f} us CPU   "
          f"overhead {100 * (med[2] - 1):+5.1f} % CPU, {100 * (med[3] - 1):+5.1f} % wall-clock  "
          f"(CPU per round: {', '.join(f'{100 * (r[2] - 1):+.1f}' for r in rows)})")
    return med[2]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=5, help="rounds of RodEnv and of the vector env")
    ap.add_argument("--mdp-rounds", type=int, default=15,
                    help="rounds of MdpEnv (short loops, many rounds: a step costs ms and the load drifts)")
    ap.add_argument("--quick", action="store_true", help="fewer steps (a smoke run)")
    ap.add_argument("--vector-only", action="store_true", help="only the vector env's speed-up")
    ap.add_argument("--core-ceiling", action="store_true",
                    help="first measure what the machine's cores give (a loop pinned to each, alone and together)")
    ap.add_argument("--vector-envs", type=lambda v: [int(x) for x in v.split(",")], default=[2, 8],
                    help="the vector env's sizes, comma-separated (default 2,8)")
    a = ap.parse_args()
    scale = 0.1 if a.quick else 1.0
    rod_steps, mdp_steps = int(4000 * scale), max(3, int(30 * scale))
    print(f"cores: {os.cpu_count()}, load average: {os.getloadavg()[0]:.2f} (shared machine: figures are noisy)")

    action = np.zeros(16)
    action[2::4] = 1.0  # full speed,
    action[3::4] = 1.0  # full torque, rods to the centre and down
    if a.core_ceiling:
        core_ceiling(action)
    r_rod = r_mdp = None
    if not a.vector_only:
        r_rod, r_mdp = overheads(a, action, rod_steps, mdp_steps)
    vector(a, action, rod_steps, mdp_steps)
    if r_rod is not None:
        print(f"targets (CPU time): RodEnv overhead <= 15 % ({'met' if r_rod <= 1.15 else 'missed'}), "
              f"MdpEnv <= 5 % ({'met' if r_mdp <= 1.05 else 'missed'}); vector speed-up >= 1.8x")
    print(f"load average at the end: {os.getloadavg()[0]:.2f}")


def overheads(a, action, rod_steps, mdp_steps):
    rod = kicker.RodEnv()
    r_rod = overhead("RodEnv", a.rounds, lambda: _kicker.bench_rod_steps(rod._env, action, rod_steps, 1),
                     lambda: python_rod_steps(rod, action, rod_steps, 1), rod_steps)

    mdp = kicker.MdpEnv(opponent="blocked")
    r_mdp = overhead("MdpEnv", a.mdp_rounds, lambda: _kicker.bench_mdp_steps(mdp._env, mdp_steps, 1),
                     lambda: python_mdp_steps(mdp, mdp_steps, 1), mdp_steps)
    return r_rod, r_mdp


def vector(a, action, rod_steps, mdp_steps):
    # the vector env: N envs on the machine's cores against one env playing
    # the same episodes one after the other, env-steps per second
    threads = os.cpu_count() or 1
    for name, make_single, make_vec, steps, act_single, act_vec in (
        ("RodEnv", kicker.RodEnv, lambda n: kicker.VectorEnv("RodEnv", n, threads=threads), rod_steps,
         lambda info: action, lambda infos: np.tile(action, (len(infos["cycle"]), 1))),
        ("MdpEnv", lambda: kicker.MdpEnv(opponent="blocked"),
         lambda n: kicker.VectorEnv("MdpEnv", n, threads=threads, opponent="blocked"), mdp_steps,
         lambda info: int(info["action_mask"].argmax()), lambda infos: infos["action_mask"].argmax(axis=1)),
    ):
        single = make_single()
        for n in a.vector_envs:
            vec = make_vec(n)
            per_env = max(1, steps // 2)  # each env's steps, as many for every n
            speedups, s1, s2, used1, used, cpu1, cpu2 = [], [], [], [], [], [], []
            for k in range(a.rounds):
                wall1, cores1 = single_steps_for_vector(single, n, per_env, 100 + k, act_single)
                one = n * per_env / wall1
                used1.append(cores1)
                cpu1.append(wall1 * cores1 / (n * per_env))
                wall, cores = vector_steps(vec, per_env, 100 + k, act_vec)
                many = n * per_env / wall
                used.append(cores)
                cpu2.append(wall * cores / (n * per_env))
                s1.append(one)
                s2.append(many)
                speedups.append(many / one)
            print(f"VectorEnv {name}: one env {statistics.median(s1):9.0f} steps/s   {n} envs, {threads} threads "
                  f"{statistics.median(s2):9.0f} env-steps/s   speed-up {statistics.median(speedups):.2f}x, "
                  f"cores used {statistics.median(used1):.2f} (one env), {statistics.median(used):.2f} (vector)  "
                  f"(per round: {', '.join(f'{x:.2f}' for x in speedups)}); CPU per env-step "
                  f"{statistics.median(cpu1) * 1e6:.1f} us (one env), {statistics.median(cpu2) * 1e6:.1f} us (vector)")
            vec.close()


if __name__ == "__main__":
    main()
