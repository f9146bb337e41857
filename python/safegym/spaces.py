"""Spaces with Gymnasium's attributes (shape, dtype, low, high, n, spaces, sample(), contains(), seed()).

Envs describe their spaces to from_description(), which returns real gymnasium.spaces objects when gymnasium
is importable and the numpy-only Box, Discrete and Dict below otherwise.
"""
from collections import OrderedDict

import numpy as np


class Box:
    """Real arrays of `shape` with low <= x <= high element-wise (bounds may be infinite)."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        self.dtype = np.dtype(dtype)
        self.shape = tuple(shape) if shape is not None else np.shape(low)
        self.low = np.broadcast_to(np.asarray(low, self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, self.dtype), self.shape).copy()
        self._np_random = np.random.default_rng(seed)

    @property
    def np_random(self):
        return self._np_random

    def seed(self, seed=None):
        self._np_random = np.random.default_rng(seed)
        return [seed]

    def is_bounded(self, manner="both"):
        below, above = bool(np.all(np.isfinite(self.low))), bool(np.all(np.isfinite(self.high)))
        return {"both": below and above, "below": below, "above": above}[manner]

    def sample(self):
        """Uniform where both bounds are finite, low + exponential or high - exponential where one is,
        standard normal where neither is (Gymnasium's rule)."""
        finite_low, finite_high = np.isfinite(self.low), np.isfinite(self.high)
        rng = self._np_random
        sample = rng.normal(size=self.shape)
        only_low, only_high = finite_low & ~finite_high, ~finite_low & finite_high
        sample[only_low] = self.low[only_low] + rng.exponential(size=only_low.sum())
        sample[only_high] = self.high[only_high] - rng.exponential(size=only_high.sum())
        both = finite_low & finite_high
        sample[both] = rng.uniform(self.low[both], self.high[both])
        if np.issubdtype(self.dtype, np.integer):  # integers uniform in [low, high], as Gymnasium draws them
            return rng.integers(self.low, self.high, endpoint=True, dtype=self.dtype)
        return sample.astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return bool(np.can_cast(x.dtype, self.dtype) and x.shape == self.shape
                    and np.all(x >= self.low) and np.all(x <= self.high))

    __contains__ = contains

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class Discrete:
    """The integers start .. start + n - 1."""

    def __init__(self, n, seed=None, start=0):
        self.n = int(n)
        self.start = int(start)
        self.shape = ()
        self.dtype = np.dtype(np.int64)
        self._np_random = np.random.default_rng(seed)

    @property
    def np_random(self):
        return self._np_random

    def seed(self, seed=None):
        self._np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        return np.int64(self.start + self._np_random.integers(self.n))

    def contains(self, x):
        if isinstance(x, (int, np.integer)) and not isinstance(x, bool):
            value = int(x)
        elif isinstance(x, np.ndarray) and x.shape == () and np.issubdtype(x.dtype, np.integer):
            value = int(x)
        else:
            return False
        return self.start <= value < self.start + self.n

    __contains__ = contains

    def __eq__(self, other):
        return isinstance(other, Discrete) and self.n == other.n and self.start == other.start

    def __repr__(self):
        return f"Discrete({self.n})"


class Dict:
    """Named spaces in a fixed order; a value is a dict with the same keys."""

    def __init__(self, spaces, seed=None):
        self.spaces = dict(spaces)
        self.shape = None
        self.dtype = None

    def seed(self, seed=None):
        return [space.seed(None if seed is None else seed + i)[0] for i, space in enumerate(self.spaces.values())]

    def sample(self):
        return {name: space.sample() for name, space in self.spaces.items()}

    def contains(self, x):
        return (isinstance(x, dict) and x.keys() == self.spaces.keys()
                and all(space.contains(x[name]) for name, space in self.spaces.items()))

    __contains__ = contains

    def __getitem__(self, name):
        return self.spaces[name]

    def keys(self):
        return self.spaces.keys()

    def __eq__(self, other):
        return isinstance(other, Dict) and self.spaces == other.spaces

    def __repr__(self):
        return "Dict(" + ", ".join(f"{name!r}: {space}" for name, space in self.spaces.items()) + ")"


def _space_classes():
    """gymnasium.spaces when it is installed (so isinstance checks in Gymnasium code pass), else this module."""
    try:
        import gymnasium.spaces
        return gymnasium.spaces
    except ImportError:
        import safegym.spaces
        return safegym.spaces


def from_description(description):
    """A space from an env's description: {"kind": "box", "low", "high", "shape", "dtype"}, {"kind": "discrete",
    "n"} or {"kind": "dict", "entries": [(name, box description), ...]} (the entries' order kept)."""
    classes = _space_classes()
    if description["kind"] == "dict":
        # An OrderedDict, which gymnasium.spaces.Dict keeps in order (a plain dict it would sort by key), as
        # Safety-Gymnasium builds its vision ids' spaces.
        return classes.Dict(OrderedDict((name, from_description(entry)) for name, entry in description["entries"]))
    if description["kind"] == "box":
        dtype = np.dtype(description.get("dtype", "float64"))
        return classes.Box(low=description["low"], high=description["high"], shape=description["shape"],
                           dtype=dtype)
    return classes.Discrete(description["n"])
