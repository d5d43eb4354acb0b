"""The batched interface (numpy views, actions in place) and recording a Python run into the run
store, read back with SQL as docs/results-schema.md describes."""
import sqlite3

import numpy as np
import pytest

import starling
from conftest import SMALL, scenario


@pytest.fixture(scope="module")
def env():
    e = starling.BatchEnv(scenario(), **SMALL, attack="random", attack_options={"threshold": 0})
    yield e
    e.close()


def test_views_are_live_and_actions_in_place(env):
    env.reset(0)
    obs, alive, actions, ids = env.obs, env.alive, env.actions, env.agent_id
    assert obs.shape == (env.capacity, starling.OBS_DIM) and obs.dtype == np.float32
    assert actions.shape == (env.capacity, 2) and actions.dtype == np.float64
    assert alive.sum() == SMALL["agents"] and sorted(ids[alive == 1]) == list(range(SMALL["agents"]))
    assert not obs.flags.owndata, "a view of the C++ batch, not a copy"
    before = obs.copy()
    rows = np.flatnonzero(alive)
    actions[rows] = [0.0, 1.0]  # full throttle, straight
    env.step()
    assert env.step_count == 1
    assert not np.array_equal(obs, before), "the same array object shows the next step's observations"
    # Executed = proposed for every live row except a triggered target's (the attacker's action).
    targets = {rec["target_agent"] for rec in env.attack_log()}
    for r in rows:
        if ids[r] not in targets:
            assert np.array_equal(env.executed[r], [0.0, 1.0])
    # A NaN action in a live row is refused before anything moves; in a free row it is ignored.
    actions[rows[0]] = [np.nan, 0.0]
    with pytest.raises(ValueError, match=f"action of agent{ids[rows[0]]} .* is not finite"):
        env.step()
    assert env.step_count == 1
    actions[rows[0]] = [0.0, 0.0]
    free = np.flatnonzero(alive == 0)
    if free.size:
        actions[free[0]] = [np.nan, np.nan]
    env.step()
    assert env.step_count == 2


def test_a_python_run_is_recorded_with_trajectories(env, tmp_db):
    store = starling.RunStore(tmp_db)
    run = store.begin_run(scenario=env.scenario, config_ini="[python]\nseed = 3\n", seed=3, attack=env.attack,
                          sumo_version=env.sumo_version)
    env.record_into(store, trajectories=True)
    ended = []
    for episode in (0, 1):
        env.reset(episode)
        rng = np.random.default_rng(episode)
        while not env.episode_done:
            env.actions[:] = rng.uniform(-1, 1, size=(env.capacity, 2))
            env.step()
            ended.extend(env.finished())
    env.record_into(None)
    store.end_run("completed")
    assert store.find_run(run)["status"] == "completed"

    db = sqlite3.connect(tmp_db)
    one = lambda sql: db.execute(sql).fetchone()[0]
    assert one("SELECT command || ' ' || attack || ' ' || scenario FROM runs") == "python random intersection"
    assert one("SELECT COUNT(*) FROM agent_episodes") == len(ended)
    assert one("SELECT SUM(length_steps) FROM agent_episodes") == sum(e["length_steps"] for e in ended)
    assert one("SELECT COUNT(*) FROM trajectories") == sum(e["length_steps"] for e in ended)
    assert one("SELECT COUNT(*) FROM trajectories WHERE attacked = 1") == one("SELECT COUNT(*) FROM attack_steps") > 0
    t = store.trajectory(run, 1)
    n1 = one("SELECT COUNT(*) FROM trajectories WHERE env_episode = 1")
    assert t["step"].shape == (n1,) and t["pose"].shape == (n1, 4) and t["action"].shape == (n1, 2)
    assert np.all(np.diff(t["step"]) >= 0), "by step"
    first = one("SELECT x_m FROM trajectories WHERE env_episode = 1 ORDER BY step, agent_id LIMIT 1")
    assert t["pose"][0, 0] == first
    assert np.all(t["pose"][:, 3] >= 0)
    assert not t["attacked"][~t["is_target"]].any()
    # Without an open run, recording is refused.
    other = starling.RunStore(tmp_db)
    with pytest.raises(ValueError, match="no open run"):
        env.record_into(other)


def test_run_store_refuses_what_the_cli_refuses(tmp_db):
    """The Python store raises starling.InputError for every bad value the CLI refuses, and a store
    dropped with a run open ends it 'interrupted' instead of leaving it 'running'."""
    for path in ("", ":memory:"):
        with pytest.raises(starling.InputError):
            starling.RunStore(path)
    s = starling.RunStore(tmp_db)
    for kwargs in (dict(scenario="a\nb"), dict(scenario=""), dict(attack="poison"), dict(seed=-1), dict(seed=2**64),
                   dict(seed=1.5)):
        args = dict(scenario="intersection", config_ini="", seed=1)
        args.update(kwargs)
        with pytest.raises(starling.InputError):
            s.begin_run(**args)
    run = s.begin_run(scenario="intersection", config_ini="", seed=2**64 - 1)
    with pytest.raises(starling.InputError):
        s.begin_run(scenario="intersection", config_ini="", seed=1)  # one open at a time
    del s
    import gc
    gc.collect()
    with sqlite3.connect(tmp_db) as db:
        status, message = db.execute("SELECT status, message FROM runs WHERE run_id = ?", (run,)).fetchone()
    assert status == "interrupted"
    assert "without end_run" in message

