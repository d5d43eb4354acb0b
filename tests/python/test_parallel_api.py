"""ParallelEnv against PettingZoo's parallel API rules (in the spirit of parallel_api_test) and its
bad-input contract. One env for the whole file: libsumo holds one simulation per process."""
import math

import numpy as np
import pytest

import starling
from conftest import SMALL, scenario

ATTACK = dict(attack="anti-correlated", attack_options={"threshold": 0})


@pytest.fixture(scope="module")
def env():
    e = starling.ParallelEnv(scenario(), **SMALL, **ATTACK)
    yield e
    e.close()


def random_actions(env, rng):
    return {a: rng.uniform(-1, 1, size=2) for a in env.agents}


def play(env, seed, rng_seed, max_steps=10_000):
    """Plays a whole env episode; returns the per-step tuples."""
    rng = np.random.default_rng(rng_seed)
    obs, infos = env.reset(seed=seed)
    steps = [(obs, infos)]
    for _ in range(max_steps):
        if not env.agents:
            break
        steps.append(env.step(random_actions(env, rng)))
    return steps


def test_api_conformance(env):
    rng = np.random.default_rng(0)
    obs, infos = env.reset(seed=0)
    assert isinstance(obs, dict) and isinstance(infos, dict)
    assert set(obs) == set(env.agents) == set(infos)
    assert len(env.agents) == SMALL["agents"]
    assert set(env.agents) <= set(env.possible_agents)
    assert env.num_agents == len(env.agents) and env.max_num_agents == len(env.possible_agents)
    obs_space, act_space = env.observation_space("agent0"), env.action_space("agent0")
    assert obs_space.shape == (starling.OBS_DIM,) and act_space.shape == (2,)
    finished, seen, ended_agents = set(), set(env.agents), 0
    steps = 0
    while env.agents:
        live_before = list(env.agents)
        obs, rew, term, trunc, infos = env.step(random_actions(env, rng))
        steps += 1
        # Every dict has the same keys: the agents that acted plus those spawned in the step.
        assert set(obs) == set(rew) == set(term) == set(trunc) == set(infos)
        assert set(live_before) <= set(obs)
        assert set(env.agents) <= set(obs)
        assert set(env.agents) <= set(env.possible_agents)
        for a in env.agents:
            assert a not in finished, f"{a} came back after its episode ended"
        new = set(env.agents) - seen
        for a in new:  # fresh names only: never one seen before in this env episode
            assert int(a[5:]) > max(int(s[5:]) for s in seen)
        seen |= new
        for a, o in obs.items():
            assert o.dtype == np.float32 and o.shape == (starling.OBS_DIM,)
            assert obs_space.contains(o), f"{a}'s observation leaves [0, 1]"
            assert isinstance(rew[a], float) and math.isfinite(rew[a])
            # Spaces are stable per agent: the same object on every call.
            assert env.observation_space(a) is obs_space and env.action_space(a) is act_space
            if term[a] or trunc[a]:
                finished.add(a)
                ended_agents += 1
                assert a not in env.agents
                assert infos[a]["outcome"] in starling.OUTCOMES
                assert infos[a]["episode"]["outcome"] == infos[a]["outcome"]
                assert term[a] == (infos[a]["outcome"] != "timeout")
            else:
                assert "outcome" not in infos[a]
                assert a in env.agents
    # Every car the episode spawned ended exactly once (the hard stop truncates the rest).
    assert ended_agents == len(seen) == len(finished)
    assert steps <= SMALL["hard_stop"]
    with pytest.raises(ValueError, match="call reset"):
        env.step({})


def test_seeds_reproduce_and_differ(env):
    a = play(env, seed=5, rng_seed=11)
    b = play(env, seed=5, rng_seed=11)
    c = play(env, seed=6, rng_seed=11)
    assert len(a) == len(b)
    for (sa, sb) in zip(a, b):
        assert sa[0].keys() == sb[0].keys()
        for k in sa[0]:
            assert np.array_equal(sa[0][k], sb[0][k])
        if len(sa) == 5:
            assert sa[1] == sb[1] and sa[2] == sb[2] and sa[3] == sb[3]
    first_a, first_c = a[0][0], c[0][0]
    assert any(not np.array_equal(first_a[k], first_c[k]) for k in first_a), "another seed, another episode"
    # reset() without a seed continues with the next env episode number.
    env.reset(seed=7)
    obs_next, _ = env.reset()
    obs_8, _ = env.reset(seed=8)
    assert all(np.array_equal(obs_next[k], obs_8[k]) for k in obs_8)


def test_attacker_target_and_outcomes_in_infos(env):
    steps = play(env, seed=1, rng_seed=2)
    targets = {a for s in steps[1:] for a, i in s[4].items() if i["is_target"]}
    attacked = {a for s in steps[1:] for a, i in s[4].items() if i["attacked"]}
    assert targets == {"agent2"}, "index mode: the third car spawned is the target"
    assert attacked <= targets and attacked, "threshold 0: the target is attacked whenever it has a neighbour"
    ended = {a: i["episode"] for s in steps[1:] for a, i in s[4].items() if "episode" in i}
    assert ended["agent2"]["is_target"] and ended["agent2"]["attacked_steps"] > 0
    attacked_steps = sum(1 for s in steps[1:] for a, i in s[4].items() if a == "agent2" and i["attacked"])
    assert ended["agent2"]["attacked_steps"] == attacked_steps


def test_bad_input_raises_clear_errors(env):
    env.reset(seed=0)
    good = {a: [0.0, 0.1] for a in env.agents}
    some = env.agents[0]
    with pytest.raises(ValueError, match=r"action of agent\d+ must have shape \(2,\)"):
        env.step({**good, some: [0.0, 0.1, 0.2]})
    with pytest.raises(ValueError, match=r"action of agent\d+ is not finite"):
        env.step({**good, some: [float("nan"), 0.0]})
    with pytest.raises(ValueError, match="not finite"):
        env.step({**good, some: [0.0, float("inf")]})
    with pytest.raises(KeyError, match="unknown agent 'agent9999'"):
        env.step({**good, "agent9999": [0.0, 0.0]})
    with pytest.raises(ValueError, match="no action for live agent"):
        env.step({a: v for a, v in good.items() if a != some})
    with pytest.raises(TypeError, match="must be a dict"):
        env.step([0.0, 0.0])
    with pytest.raises(starling.InputError, match="is complex"):
        env.step({**good, some: np.array([0.1 + 2j, 0.0])})
    with pytest.raises(KeyError, match="unknown agent"):
        env.observation_space("car7")
    with pytest.raises(ValueError, match="seed must be a non-negative integer"):
        env.reset(seed=-1)
    # The refused steps changed nothing: the episode is still at its start.
    assert env.batch.step_count == 0
    env.step(good)
    assert env.batch.step_count == 1
    # Bad constructor arguments are refused before SUMO starts (the open env keeps running).
    with pytest.raises(ValueError, match="unknown attack option 'treshold'"):
        starling.ParallelEnv(scenario(), attack="random", attack_options={"treshold": 1})
    with pytest.raises(ValueError, match="random"):
        starling.ParallelEnv(scenario(), attack="randm")
    # A second simulation in the same process is refused (libsumo holds one).
    with pytest.raises(RuntimeError, match="already running"):
        starling.ParallelEnv(scenario())
