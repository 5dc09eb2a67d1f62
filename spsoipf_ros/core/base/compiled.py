"""``jit``: numba's nopython compiler for the core's few sequential loops, cached on disk,
or, where numba is not installed, the plain Python function (same results, slower)."""
try:
    from numba import njit
except ImportError:                   # pragma: no cover - numba is in requirements.txt
    njit = None


def jit(function):
    """The compiled ``function`` (numba.njit(cache=True)), or ``function`` itself.

    Division follows numpy's error model (x / 0 is inf or nan, no ZeroDivisionError): the
    check Python's model makes before every division keeps a loop that divides from being
    vectorised (eq. 4's repulsion twice as slow); the core's kernels guard their own
    divisions, so their results are the same."""
    return function if njit is None else njit(cache=True, error_model='numpy')(function)
