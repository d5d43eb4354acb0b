"""An env episode played twice in one process (from Python: reset(0) again) plays the same."""
import numpy as np

import starling
from conftest import scenario


def test_the_same_env_episode_plays_again_exactly():
    """Episode 0 played twice in one process (stopped mid-way, then from its start): every car the
    first play left in SUMO is gone, its ids are free, and the replay equals the first play.
    At full agent count on the intersection the first play leaves a car SUMO does not list."""
    big = None
    def play(steps):
        out = []
        for _ in range(steps):
            if big.episode_done:
                break
            big.actions[:] = [0.0, 0.3]
            big.step()
            out.append((big.agent_id.copy(), big.obs.copy()))
        return out

    big = starling.BatchEnv(scenario(), seed=1)
    try:
        big.reset(0)
        first = play(300)
        big.reset(0)
        again = play(300)
        assert len(first) == len(again) == 300
        for (ia, oa), (ib, ob) in zip(first, again):
            assert np.array_equal(ia, ib) and np.array_equal(oa, ob)
    finally:
        big.close()
