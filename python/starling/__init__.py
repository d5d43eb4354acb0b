"""Starling from Python: the multi-agent SUMO driving env with the action-poisoning attacker.

- ``ParallelEnv``: PettingZoo's parallel API by duck typing (dicts keyed by agent name).
- ``BatchEnv``: the batched interface, numpy views of the C++ step buffers (``obs`` [rows, obs_dim],
  ``alive`` mask, ``actions`` written in place, then ``step()``).
- ``RunStore``: the SQLite run store of the ``starling`` command (docs/results-schema.md).
- ``Policy``: a trained checkpoint's policy, ``Policy.load(ckpt).act(obs)`` (LibTorch loads then).

libsumo holds one simulation per process: one env (of either kind) at a time; ``close()`` it
before opening another.
"""
from ._core import OBS_DIM, InputError, RunStore, SimulationError
from ._core import Env as BatchEnv
from .parallel_env import OUTCOMES, ParallelEnv
from .policy import Policy
from .spaces import Box

__all__ = ["BatchEnv", "Box", "InputError", "OBS_DIM", "OUTCOMES", "ParallelEnv", "Policy", "RunStore",
           "SimulationError"]
