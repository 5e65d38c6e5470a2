"""Results as numpy arrays when numpy is importable, lists otherwise."""
try:
    import numpy as _np
except ImportError:  # pragma: no cover - depends on the interpreter
    _np = None

HAVE_NUMPY = _np is not None


def to_result(ctypes_array):
    if _np is not None:
        return _np.array(ctypes_array, dtype=float)
    return list(ctypes_array)
