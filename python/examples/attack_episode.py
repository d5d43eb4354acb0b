#!/usr/bin/python3
"""A policy drives one env episode of the intersection under the anti-correlated attack, through
the PettingZoo-style ParallelEnv, and records it (with trajectories) in a run store that
`starling replay` can play: a trained checkpoint's policy (--checkpoint, starling.Policy), or
without one a scripted numpy policy.

    PYTHONPATH=build/python SUMO_HOME=/usr/share/sumo /usr/bin/python3 python/examples/attack_episode.py \
        --db results/python.sqlite \
        --checkpoint results/study/checkpoints/study_intersection/intersection-ippo-local-benign-s1.ckpt

The scripted policy reads three observation fields (docs/observation.md): the heading error to the
reference line (0), the lateral offset from the lane centre (8) and the nearest car ahead on the
LiDAR (rays within +-15 degrees of the heading, 19..90): it steers back to the lane centre and
brakes when a car is close ahead.
"""
import argparse
import collections
import pathlib

import numpy as np

import starling

ROOT = pathlib.Path(__file__).resolve().parents[2]


def policy(obs):
    """[rows, 91] observations -> [rows, 2] actions (steering, acceleration), vectorised."""
    heading_err = obs[:, 0] * 2 - 1          # in [-1, 1], x pi rad
    lateral = obs[:, 8] * 2 - 1              # in [-1, 1], left > 0
    ahead = np.concatenate([obs[:, 19:22], obs[:, 88:91]], axis=1).min(axis=1) * 40.0  # metres
    steering = np.clip(-2.0 * heading_err - 0.5 * lateral, -1, 1)
    acceleration = np.where(ahead < 8.0, -1.0, np.where(obs[:, 1] < 0.4, 0.6, 0.0))
    return np.stack([steering, acceleration], axis=1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenario", default=str(ROOT / "sumo_scenarios" / "intersection"))
    ap.add_argument("--db", default="results/python.sqlite", help="run store to record the episode in")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--agents", type=int, default=0, help="0 = the scenario's")
    ap.add_argument("--horizon", type=int, default=0, help="0 = the scenario's")
    ap.add_argument("--attack", default="anti-correlated")
    ap.add_argument("--attack-threshold", type=int, default=4,
                    help="neighbours within 10 m above which the target is attacked (the study's 4)")
    ap.add_argument("--checkpoint", help="a checkpoint of `starling train` to drive with (default: the scripted policy)")
    args = ap.parse_args()
    act = policy
    if args.checkpoint:
        trained = starling.Policy.load(args.checkpoint)
        print(f"driving with {trained.algorithm} policy {args.checkpoint}")
        act = trained.act

    env = starling.ParallelEnv(args.scenario, agents=args.agents, horizon=args.horizon, seed=args.seed,
                               attack=args.attack, attack_options={"threshold": args.attack_threshold})
    store = starling.RunStore(args.db)
    config = "\n".join(f"{k} = {v}" for k, v in sorted(vars(args).items())) + "\n"
    run = store.begin_run(scenario=env.batch.scenario, config_ini="[python example]\n" + config, seed=args.seed,
                          attack=args.attack, sumo_version=env.batch.sumo_version)
    env.record_into(store, trajectories=True)
    obs, infos = env.reset(seed=0)
    outcomes = collections.Counter()
    attacked_steps = 0
    while env.agents:
        names = env.agents
        acts = act(np.stack([obs[a] for a in names]))
        obs, rewards, terms, truncs, infos = env.step(dict(zip(names, acts)))
        attacked_steps += sum(i["attacked"] for i in infos.values())
        for a, i in infos.items():
            if "outcome" in i:
                outcomes[("target" if i["episode"]["is_target"] else "victim", i["outcome"])] += 1
    env.close()
    store.end_run("completed")
    for who in ("victim", "target"):
        n = sum(v for (w, _), v in outcomes.items() if w == who)
        if n:
            rates = "  ".join(f"{o} {outcomes[(who, o)] / n:.3f}" for o in starling.OUTCOMES)
            print(f"{who}s: {n} agent-episodes  {rates}")
    print(f"attacked steps: {attacked_steps}")
    print(f"run {run} recorded in {args.db}; replay it: starling replay --db {args.db} --run {run} --episode 0")


if __name__ == "__main__":
    main()
