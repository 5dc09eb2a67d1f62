"""``jit``: numba's nopython compiler for the core's few sequential loops, cached on disk,
or, where numba is not installed, the plain Python function (same results, slower)."""
try:
    from numba import njit
except ImportError:                   # pragma: no cover - numba is in requirements.txt
    njit = None


def jit(function):
    """The compiled ``function`` (numba.njit(cache=True)), or ``function`` itself."""
    return function if njit is None else njit(cache=True)(function)
