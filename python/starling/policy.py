"""A trained policy from a checkpoint of ``starling train``, acting on the env's observations.

    policy = starling.Policy.load("results/checkpoints/my-run/latest-ippo.ckpt")
    actions = policy.act(obs)            # {agent: obs} -> {agent: action}, or [rows, 91] -> [rows, 2]

It acts as ``starling eval`` does: observations normalised with the checkpoint's normaliser (when
its run used ``--obs-norm``), CoPO's LCF at its distribution's mean, the policy's mean action
(``deterministic=False`` samples N(mean, std)), every action clipped to [-1, 1] as the env executes
it. The network's shape is read from the checkpoint. LibTorch is loaded on the first ``load``.
"""
import numpy as np


class Policy:
    """A checkpoint's policy; make one with :meth:`Policy.load`."""

    def __init__(self, core):
        self._core = core

    @classmethod
    def load(cls, checkpoint, precision="fp32", obs_clip=10.0, seed=0):
        """Loads ``checkpoint`` (a ``latest-<algo>.ckpt`` or ``iter-*.ckpt`` file).

        precision: ``fp32``, ``bf16`` or ``auto`` (the hidden layers' compute type, as ``--precision``);
        obs_clip: the run's ``--obs-clip`` (used only when it normalised observations); seed: the
        generator of sampled actions. Raises starling.InputError for a missing, corrupt or foreign file.
        """
        from . import _policy  # LibTorch loads here, not on `import starling`

        if not isinstance(checkpoint, (str, bytes)) and not hasattr(checkpoint, "__fspath__"):
            from ._core import InputError

            raise InputError(f"Policy.load takes a checkpoint path, got {checkpoint!r}")
        import os

        return cls(_policy.Policy(os.fsdecode(checkpoint), str(precision), float(obs_clip), int(seed)))

    @property
    def algorithm(self):
        """The checkpoint's algorithm: ippo, ippo-local, mfpo or copo."""
        return self._core.algorithm

    @property
    def obs_dim(self):
        return self._core.obs_dim

    @property
    def seed(self):
        """The seed of the run that trained the checkpoint (None for checkpoints that predate it)."""
        return self._core.seed

    @property
    def log_std(self):
        """The policy's state-independent log standard deviations (steering, acceleration)."""
        return self._core.log_std

    def act(self, obs, deterministic=True):
        """Actions for observations: a dict {agent: obs[obs_dim]} gives {agent: action[2]} (ParallelEnv's
        step takes it as it is); an array [rows, obs_dim] gives an array [rows, 2]."""
        if isinstance(obs, dict):
            names = list(obs)
            if not names:
                return {}
            acts = self._core.act(np.stack([np.asarray(obs[a], dtype=np.float32) for a in names]), deterministic)
            return dict(zip(names, acts))
        return self._core.act(np.asarray(obs, dtype=np.float32), deterministic)

    def __repr__(self):
        return f"starling.Policy(algorithm={self.algorithm!r}, obs_dim={self.obs_dim})"
