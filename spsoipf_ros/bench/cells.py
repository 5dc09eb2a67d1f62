"""A number as a cell of the benchmark's markdown tables."""
import math


def fmt(x, digits=2):
    """``x`` to ``digits`` decimals; '-' for None, NaN or an infinity."""
    return '-' if x is None or (isinstance(x, float) and not math.isfinite(x)) \
        else f'{x:.{digits}f}'
