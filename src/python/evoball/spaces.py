"""Minimal stand-ins for gymnasium.spaces.Box and MultiDiscrete, used when gymnasium is not
installed (Debian 12 does not package it). Same attribute names and semantics for what the
evoball environments need: shape, dtype, low/high, nvec, sample(), contains(), seed()."""

import numpy as np


class Box:
    """A box in R^shape: every element in [low, high] (inclusive), of dtype."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.dtype = np.dtype(dtype)
        if shape is None:
            shape = np.shape(low)
        self.shape = tuple(int(s) for s in shape)
        self.low = np.full(self.shape, low, dtype=self.dtype)
        self.high = np.full(self.shape, high, dtype=self.dtype)
        self._np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        """Re-seeds sample(); returns [seed]."""
        self._np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """A uniform sample of the box."""
        return self._np_random.uniform(self.low, self.high).astype(self.dtype)

    def contains(self, x):
        """True when x has the box's shape and dtype kind and lies within the bounds."""
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype)
                and bool(np.all(x >= self.low)) and bool(np.all(x <= self.high)))

    def __contains__(self, x):
        return self.contains(x)

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class MultiDiscrete:
    """Integer vectors x with 0 <= x[i] < nvec[i]."""

    def __init__(self, nvec, dtype=np.int64, seed=None):
        self.nvec = np.asarray(nvec, dtype=dtype)
        self.dtype = np.dtype(dtype)
        self.shape = self.nvec.shape
        self._np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        """Re-seeds sample(); returns [seed]."""
        self._np_random = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        """A uniform sample."""
        return (self._np_random.random(self.shape) * self.nvec).astype(self.dtype)

    def contains(self, x):
        """True when x is an integer array of the right shape within [0, nvec)."""
        x = np.asarray(x)
        return (x.shape == self.shape and x.dtype.kind in "iu" and bool(np.all(x >= 0))
                and bool(np.all(x < self.nvec)))

    def __contains__(self, x):
        return self.contains(x)

    def __eq__(self, other):
        return isinstance(other, MultiDiscrete) and np.array_equal(self.nvec, other.nvec)

    def __repr__(self):
        return f"MultiDiscrete({self.nvec.tolist()})"
