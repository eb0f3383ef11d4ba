"""Box, Discrete and MultiDiscrete with Gymnasium's attributes (shape, dtype,
low, high, n, start, nvec, np_random, seed(), sample(), contains()), for use
without the gymnasium package. When gymnasium is importable, kicker's envs
use gymnasium.spaces instead (see kicker.envs)."""

import numpy as np


class Space:
    def __init__(self, shape, dtype, seed=None):
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self._np_random = None
        if seed is not None:
            self.seed(seed)

    @property
    def np_random(self):
        if self._np_random is None:
            self.seed()
        return self._np_random

    def seed(self, seed=None):
        seq = np.random.SeedSequence(seed)
        self._np_random = np.random.Generator(np.random.PCG64(seq))
        return [seq.entropy]

    def __contains__(self, x):
        return self.contains(x)


class Box(Space):
    """Continuous values in [low, high] per element; infinite bounds allowed."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        dtype = np.dtype(dtype)
        if shape is None:
            shape = np.shape(low) if np.ndim(low) else np.shape(high)
        super().__init__(shape, dtype, seed)
        self.low = np.broadcast_to(np.asarray(low, dtype=dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=dtype), self.shape).copy()
        if np.any(self.low > self.high):
            raise ValueError("Box: low exceeds high")
        self.bounded_below = np.isfinite(self.low)
        self.bounded_above = np.isfinite(self.high)

    def is_bounded(self, manner="both"):
        below, above = bool(np.all(self.bounded_below)), bool(np.all(self.bounded_above))
        return {"both": below and above, "below": below, "above": above}[manner]

    def sample(self):
        """uniform where both bounds are finite, shifted exponential where one
        is, normal where none is (as Gymnasium's Box samples)"""
        r = self.np_random
        x = np.empty(self.shape, dtype=np.float64)
        both = self.bounded_below & self.bounded_above
        lower = self.bounded_below & ~self.bounded_above
        upper = ~self.bounded_below & self.bounded_above
        free = ~self.bounded_below & ~self.bounded_above
        x[both] = r.uniform(self.low[both], self.high[both])
        x[lower] = self.low[lower] + r.exponential(size=lower.sum())
        x[upper] = self.high[upper] - r.exponential(size=upper.sum())
        x[free] = r.normal(size=free.sum())
        return x.astype(self.dtype)

    def contains(self, x):
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError):
                return False
        return bool(
            np.can_cast(x.dtype, self.dtype)
            and x.shape == self.shape
            and np.all(x >= self.low)
            and np.all(x <= self.high)
        )

    def __eq__(self, other):
        return (
            isinstance(other, Box)
            and self.shape == other.shape
            and self.dtype == other.dtype
            and np.array_equal(self.low, other.low)
            and np.array_equal(self.high, other.high)
        )

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class Discrete(Space):
    """The integers start, ..., start + n - 1."""

    def __init__(self, n, seed=None, start=0):
        if int(n) <= 0:
            raise ValueError(f"Discrete: n = {n} must be positive")
        super().__init__((), np.int64, seed)
        self.n = np.int64(n)
        self.start = np.int64(start)

    def sample(self, mask=None):
        """uniform, or uniform among the actions where mask (int8, 1 =
        allowed) is 1 (Gymnasium's masked sampling; start if none is)"""
        if mask is None:
            return np.int64(self.start + self.np_random.integers(self.n))
        mask = np.asarray(mask)
        if mask.dtype != np.int8 or mask.shape != (self.n,):
            raise ValueError(f"Discrete.sample: the mask must be an int8 array of shape ({self.n},)")
        allowed = np.flatnonzero(mask == 1)
        if allowed.size == 0:
            return self.start
        return np.int64(self.start + self.np_random.choice(allowed))

    def contains(self, x):
        if isinstance(x, (int, np.integer)) and not isinstance(x, bool):
            v = int(x)
        elif isinstance(x, np.ndarray) and x.shape == () and np.issubdtype(x.dtype, np.integer):
            v = int(x)
        else:
            return False
        return bool(self.start <= v < self.start + self.n)

    def __eq__(self, other):
        return isinstance(other, Discrete) and self.n == other.n and self.start == other.start

    def __repr__(self):
        return f"Discrete({self.n})" if self.start == 0 else f"Discrete({self.n}, start={self.start})"


class MultiDiscrete(Space):
    """A vector of integers, element i in [0, nvec[i]) (a batch of Discrete)."""

    def __init__(self, nvec, seed=None):
        self.nvec = np.asarray(nvec, dtype=np.int64)
        super().__init__(self.nvec.shape, np.int64, seed)

    def sample(self):
        return self.np_random.integers(self.nvec).astype(np.int64)

    def contains(self, x):
        x = np.asarray(x)
        return bool(
            x.shape == self.shape and np.issubdtype(x.dtype, np.integer) and np.all(x >= 0) and np.all(x < self.nvec)
        )

    def __eq__(self, other):
        return isinstance(other, MultiDiscrete) and np.array_equal(self.nvec, other.nvec)

    def __repr__(self):
        return f"MultiDiscrete({self.nvec})"
