"""The Python env's observations equal the C++ env's, bit for bit, for the same seed, episode,
attacker and actions: tests/python/obs_dump.cpp plays the episode through the C++ seam in its own
process; here ParallelEnv and the batched interface play it with the same scripted actions."""
import os
import subprocess

import numpy as np

import starling
from conftest import scenario

SEED, EPISODE, AGENTS, HORIZON, STEPS = 4, 1, 8, 30, 60


def scripted(agent_id, step):
    # The same formula as python_actions() in obs_dump.cpp; exact in binary floating point.
    return [((agent_id * 7 + step * 3) % 11 - 5) / 8.0, ((agent_id * 5 + step) % 7 - 2) / 4.0]


def cpp_observations(attack):
    out = subprocess.run([os.environ["STARLING_OBS_DUMP"], scenario(), str(SEED), str(EPISODE), str(AGENTS),
                          str(HORIZON), str(STEPS), attack], check=True, capture_output=True, text=True).stdout
    obs = {}
    for line in out.splitlines():
        f = line.split()
        obs[(int(f[0]), int(f[1]))] = np.array([np.float32(x) for x in f[2:]], dtype=np.float32)
    return obs


def test_parallel_env_and_batch_observations_equal_the_cpp_env():
    cpp = cpp_observations("anti-correlated")
    assert len(cpp) > AGENTS * STEPS // 2
    py = {}
    batched = {}
    with starling.ParallelEnv(scenario(), agents=AGENTS, horizon=HORIZON, seed=SEED, attack="anti-correlated",
                              attack_options={"threshold": 0}) as env:
        obs, _ = env.reset(seed=EPISODE)
        for a, o in obs.items():
            py[(0, int(a[5:]))] = o
        for t in range(1, STEPS + 1):
            if not env.agents:
                break
            obs, *_ = env.step({a: scripted(int(a[5:]), t) for a in env.agents})
            for a in env.agents:  # the live agents (as the dump prints them)
                py[(t, int(a[5:]))] = obs[a]
        # The batched interface on the same env: same episode, actions written in place.
        b = env.batch
        b.reset(EPISODE)
        for t in range(0, STEPS + 1):
            if t > 0:
                if b.episode_done:
                    break
                rows = np.flatnonzero(b.alive)
                for r in rows:
                    b.actions[r] = scripted(int(b.agent_id[r]), t)
                b.step()
            for r in np.flatnonzero(b.alive):
                batched[(t, int(b.agent_id[r]))] = b.obs[r].copy()
    assert py.keys() == cpp.keys()
    assert batched.keys() == cpp.keys()
    for k in cpp:
        assert np.array_equal(py[k], cpp[k]), f"step {k[0]} agent{k[1]}: ParallelEnv obs differs from the C++ env's"
        assert np.array_equal(batched[k], cpp[k]), f"step {k[0]} agent{k[1]}: batched obs differs"
