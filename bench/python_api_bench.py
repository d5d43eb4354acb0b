#!/usr/bin/python3
"""Benchmark, not a test: the Python API's step against the C++ env step, in the same run.

For each scenario at its full agent count (the manifest's), the same env episode (episode 0,
every car driving the constant action steering 0, acceleration 0.3) is stepped three ways,
interleaved over rounds, in one process and on one env:
  native   BatchEnv.native_steps(n): the C++ seam step in a C++ loop, each step timed in C++ (the baseline)
  batched  Python loop: write BatchEnv.actions in place, BatchEnv.step()
  dict     Python loop: ParallelEnv.step({name: action}) with the returned dicts
Each scenario runs in its own process (libsumo holds one simulation per process).

    PYTHONPATH=build/python SUMO_HOME=/usr/share/sumo /usr/bin/python3 bench/python_api_bench.py \
        [--steps 300] [--rounds 3] [--out bench/results/python_api.txt]
"""
import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
ACTION = (0.0, 0.3)


def measure(scenario, steps, rounds):
    import numpy as np
    import starling

    env = starling.ParallelEnv(str(ROOT / "sumo_scenarios" / scenario), seed=1)
    b = env.batch
    # Per round and step, the wall time of that step in each mode. The three modes step the same
    # episode with the same actions, so step i costs the env the same in all of them; the
    # estimate per mode is the sum over steps of the fastest round (what the machine's other load
    # added to a step is never negative, so the minimum is the least disturbed measurement).
    per_step = {"native": [], "batched": [], "dict": []}
    act = np.array(ACTION)
    clock = time.perf_counter
    for _ in range(rounds):
        b.reset(0)
        per_step["native"].append(np.asarray(b.native_steps(steps, *ACTION)))

        b.reset(0)
        t = np.empty(steps)
        for i in range(steps):
            t0 = clock()
            if b.episode_done:
                b.reset(b.episode + 1)
            b.actions[:] = act
            b.step()
            t[i] = clock() - t0
        per_step["batched"].append(t)

        env.reset(seed=0)
        t = np.empty(steps)
        for i in range(steps):
            t0 = clock()
            if not env.agents:
                env.reset()
            env.step({a: act for a in env.agents})
            t[i] = clock() - t0
        per_step["dict"].append(t)
    env.close()
    est = {k: float(np.min(np.stack(v), axis=0).sum()) for k, v in per_step.items()}
    med = {k: float(np.median([x.sum() for x in v])) for k, v in per_step.items()}
    return {"scenario": scenario, "agents": b.agents, "steps": steps, "rounds": rounds,
            "ms_per_step": {k: 1000 * v / steps for k, v in est.items()},
            "median_ms_per_step": {k: 1000 * v / steps for k, v in med.items()}}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--steps", type=int, default=300)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--scenarios", default="intersection,roundabout,bottleneck,grid")
    ap.add_argument("--out", default="", help="also write the table here")
    ap.add_argument("--one", default="", help=argparse.SUPPRESS)  # internal: measure one scenario
    args = ap.parse_args()
    if args.one:
        print(json.dumps(measure(args.one, args.steps, args.rounds)))
        return
    rows = []
    for scn in args.scenarios.split(","):
        r = subprocess.run([sys.executable, __file__, "--one", scn, "--steps", str(args.steps), "--rounds",
                            str(args.rounds)], capture_output=True, text=True, env=os.environ)
        if r.returncode != 0:
            sys.exit(f"{scn}: {r.stderr}")
        rows.append(json.loads(r.stdout.strip().splitlines()[-1]))
        print(f"{scn} done", file=sys.stderr)
    lines = [f"Python API step vs the C++ env step (same process, same env and episode), full agent count, "
             f"{args.steps} steps x {args.rounds} rounds, constant action {ACTION}",
             "ms/step: per step the fastest of the rounds, summed over steps; (median) = median round, for the noise",
             "",
             f"{'scenario':<14}{'agents':>7}{'C++ ms/step':>13}{'batched ms':>12}{'dict ms':>10}"
             f"{'batched/C++':>13}{'dict/C++':>10}{'(median) batched/C++':>22}{'dict/C++':>10}"]
    for r in rows:
        m, d = r["ms_per_step"], r["median_ms_per_step"]
        lines.append(f"{r['scenario']:<14}{r['agents']:>7}{m['native']:>13.3f}{m['batched']:>12.3f}{m['dict']:>10.3f}"
                     f"{m['batched'] / m['native']:>13.3f}{m['dict'] / m['native']:>10.3f}"
                     f"{d['batched'] / d['native']:>22.3f}{d['dict'] / d['native']:>10.3f}")
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if args.out:
        pathlib.Path(args.out).write_text(text)


if __name__ == "__main__":
    main()
