"""starling.Policy: a checkpoint of `starling train` acting from Python as `starling eval` does.

The checkpoint is the study's committed ippo-local benign seed-1 flock (results/study/checkpoints),
whose eval runs (10 env episodes) scored victims' success .68-.72 (results/study/.../report)."""
import math
import os
import subprocess
import sys

import numpy as np
import pytest

import starling
from conftest import SOURCE_DIR, scenario

CKPT = SOURCE_DIR / "results/study/checkpoints/study_intersection/intersection-ippo-local-benign-s1.ckpt"


@pytest.fixture(scope="module")
def policy():
    return starling.Policy.load(CKPT)


def observations(seed=0, rows=6):
    """Real observations of live agents, a few env steps into an intersection episode."""
    env = starling.ParallelEnv(scenario(), agents=rows, horizon=40, seed=3)
    obs, _ = env.reset(seed=seed)
    for _ in range(5):
        obs, *_ = env.step({a: np.zeros(2, np.float32) for a in env.agents})
    env.close()
    return np.stack([obs[a] for a in sorted(obs)])


def test_shape_and_algorithm_come_from_the_checkpoint(policy):
    assert policy.algorithm == "ippo-local"
    assert policy.obs_dim == starling.OBS_DIM
    assert len(policy.log_std) == 2 and all(math.isfinite(s) for s in policy.log_std)


def test_deterministic_actions_are_repeatable_and_in_range(policy):
    obs = observations()
    a1, a2 = policy.act(obs), policy.act(obs)
    assert a1.shape == (len(obs), 2) and a1.dtype == np.float32
    np.testing.assert_array_equal(a1, a2)
    assert np.all(np.abs(a1) <= 1)
    # A row's action does not depend on the other rows of the batch (up to the GEMM's rounding,
    # whose blocking follows the batch size: a few ulps).
    np.testing.assert_allclose(policy.act(obs[2:3]), a1[2:3], rtol=1e-5, atol=1e-6)
    # The dict form (ParallelEnv's) gives the same actions under the agents' names.
    named = policy.act({f"agent{i}": o for i, o in enumerate(obs)})
    np.testing.assert_array_equal(np.stack([named[f"agent{i}"] for i in range(len(obs))]), a1)


def test_samples_are_the_gaussian_around_the_mean_clipped(policy):
    # One observation many times: the sample's median is the mean action and its interquartile
    # range 1.349 std (a normal's quartiles, untouched by clipping at +-1 while they lie inside).
    obs = observations()[:1]
    mean = policy.act(obs)[0]
    std = np.exp(np.array(policy.log_std))
    n = 20000
    samples = starling.Policy.load(CKPT, seed=7).act(np.repeat(obs, n, axis=0), deterministic=False)
    assert np.all(np.abs(samples) <= 1)
    for j in range(2):
        q1, med, q3 = np.quantile(samples[:, j], [0.25, 0.5, 0.75])
        if not (-1 < mean[j] - 0.6745 * std[j] and mean[j] + 0.6745 * std[j] < 1):
            continue  # a quartile beyond the clip: the check does not apply to this action
        se_median = 1.2533 * std[j] / math.sqrt(n)
        assert abs(med - mean[j]) < 5 * se_median, (j, med, mean[j])
        assert abs((q3 - q1) / (1.349 * std[j]) - 1) < 0.05, (j, q3 - q1, std[j])


def test_the_trained_flock_drives_the_intersection(tmp_db):
    # One full env episode under the example (no attack): the trained flock's victims succeed as
    # in the study's eval runs, where the scripted lane-keeper and a standing flock do not.
    r = subprocess.run([sys.executable, str(SOURCE_DIR / "python/examples/attack_episode.py"), "--db", tmp_db,
                        "--attack", "benign", "--checkpoint", str(CKPT)],
                       capture_output=True, text=True, env=os.environ)
    assert r.returncode == 0, r.stderr
    assert "driving with ippo-local policy" in r.stdout
    line = next(l for l in r.stdout.splitlines() if l.startswith("victims: "))
    success = float(line.split("success ")[1].split()[0])
    assert success >= 0.5, line


def test_bad_checkpoints_and_observations_are_refused_in_plain_words(tmp_path, policy):
    with pytest.raises(starling.InputError, match="does not exist"):
        starling.Policy.load(tmp_path / "none.ckpt")
    junk = tmp_path / "junk.ckpt"
    junk.write_bytes(b"not a checkpoint")
    with pytest.raises(starling.InputError, match="junk.ckpt"):
        starling.Policy.load(junk)
    with pytest.raises(starling.InputError, match=r"shape \[rows, 91\]"):
        policy.act(np.zeros((3, 90), np.float32))
    with pytest.raises(starling.InputError, match="checkpoint path"):
        starling.Policy.load(42)
