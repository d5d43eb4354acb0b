"""Observation and action spaces: Gymnasium's Box when Gymnasium is importable, else a small
Box with the same fields (low, high, shape, dtype) and methods (sample, contains, seed)."""
import numpy as np

try:  # Gymnasium is not in Debian 12; use its Box when the user has it
    from gymnasium.spaces import Box as _GymBox
except ImportError:  # pragma: no cover - depends on the machine
    _GymBox = None


class _SmallBox:
    """A Box-like space: every component within [low, high]."""

    def __init__(self, low, high, shape, dtype=np.float32):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)
        self._rng = np.random.default_rng()

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        return self._rng.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high))

    __contains__ = contains

    def __eq__(self, other):
        return (isinstance(other, _SmallBox) and self.shape == other.shape and self.dtype == other.dtype
                and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))

    def __repr__(self):
        return f"Box({self.low.flat[0]}, {self.high.flat[0]}, {self.shape}, {self.dtype})"


def Box(low, high, shape, dtype=np.float32):
    """Gymnasium's Box if importable, else the small one."""
    if _GymBox is not None:
        return _GymBox(low=low, high=high, shape=tuple(shape), dtype=dtype)
    return _SmallBox(low, high, shape, dtype)
