"""Input checks shared by the helpers: each failure names the argument and the problem.

Every public function of armbook passes its arguments through one of these before any
arithmetic, so that a wrong shape, a NaN or a string gets armbook's own message instead of an
exception from deep inside numpy or MuJoCo.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

from armbook.errors import InputTypeError, InputValueError


def finite_number(name: str, value, unit: str = "") -> float:
    """``value`` as a float, or an error unless it is a finite real number (not a bool, str or complex)."""
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise InputTypeError(f"{name} must be a real number{f' ({unit})' if unit else ''}, got {value!r}")
    v = float(value)
    if not math.isfinite(v):
        raise InputValueError(f"{name}{f' ({unit})' if unit else ''} must be finite, got {v}")
    return v


def positive_number(name: str, value, unit: str = "") -> float:
    """``value`` as a float, or an error unless it is a finite number > 0."""
    v = finite_number(name, value, unit)
    if v <= 0:
        raise InputValueError(f"{name} must be a finite number > 0, got {value!r}")
    return v


def positive_length(name: str, value) -> float:
    """``value`` as a float, or ValueError unless it is a finite number > 0 (metres)."""
    try:
        v = finite_number(name, value, "metres")
    except TypeError:
        raise InputTypeError(f"{name} must be a number (metres), got {value!r}") from None
    if v <= 0:
        raise InputValueError(f"{name} must be a length > 0 m, got {v}")
    return v


def whole_number(name: str, value, minimum: int = 1) -> int:
    """``value`` as an int, or an error unless it is a whole number >= ``minimum`` (no bool, no float)."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
        raise InputValueError(f"{name} must be a whole number >= {minimum}, got {value!r}")
    return int(value)


def float_array(name: str, value, shape: tuple[int, ...] | None = None) -> np.ndarray:
    """``value`` as a float array (of ``shape`` if given); NaN is allowed here, complex and text are not."""
    if type(value) is np.ndarray and value.dtype == np.float64:  # the common case, checked in one step
        if shape is not None and value.shape != shape:
            raise InputValueError(f"{name} must have shape {shape}, got {value.shape}")
        return value
    if isinstance(value, (str, bytes)) or value is None:
        raise InputTypeError(f"{name} must be an array of numbers, got {value!r}")
    try:
        arr = np.asarray(value)
    except (TypeError, ValueError):  # ragged lists and the like
        raise InputTypeError(f"{name} must be an array of numbers, got {value!r}") from None
    if arr.dtype == object or np.iscomplexobj(arr) or arr.dtype.kind in "USVb":  # b: True is not a number
        raise InputTypeError(f"{name} must be an array of real numbers, got {type(value).__name__} of {arr.dtype}")
    try:
        arr = arr.astype(float)
    except (TypeError, ValueError):
        raise InputTypeError(f"{name} must be an array of numbers, got {value!r}") from None
    if shape is not None and arr.shape != shape:
        raise InputValueError(f"{name} must have shape {shape}, got {arr.shape}")
    return arr


def finite_vector(name: str, value, size: int | None = None, what: str = "") -> np.ndarray:
    """``value`` as a 1-D float array (of ``size`` entries if given) with no NaN or inf.

    ``what`` says what the size must match, for the message ("J's 3 rows").
    """
    v = float_array(name, value)
    if v.ndim != 1 or (size is not None and v.shape[0] != size):
        expected = f"({size},)" if size is not None else "a 1-D vector"
        match = f" to match {what}" if what else ""
        raise InputValueError(f"{name} must have shape {expected}{match}, got shape {v.shape}")
    if not np.all(np.isfinite(v)):
        raise InputValueError(f"{name} must be finite, got {v}")
    return v


def finite_matrix(name: str, value, what: str = "task rows x joints") -> np.ndarray:
    """``value`` as a non-empty 2-D float array with no NaN or inf (a Jacobian, say)."""
    try:
        M = float_array(name, value)
    except TypeError:
        raise InputTypeError(f"{name} must be a matrix of numbers ({what}), got {value!r}") from None
    if M.ndim != 2 or 0 in M.shape:
        raise InputValueError(f"{name} must be a non-empty 2-D matrix ({what}), got shape {M.shape}")
    if not np.all(np.isfinite(M)):
        raise InputValueError(f"{name} must be finite; it holds NaN or inf at {np.argwhere(~np.isfinite(M)).tolist()[:3]}")
    return M


def one_of(name: str, value, options) -> str:
    """``value`` itself, or an error unless it is one of the strings ``options``."""
    if not isinstance(value, str) or value not in options:
        raise InputValueError(f"{name} must be one of {', '.join(map(repr, options))}, got {value!r}")
    return value


def instance(name: str, value, cls: type, what: str = ""):
    """``value`` itself, or InputTypeError unless it is a ``cls`` (``what`` says where one comes from)."""
    if not isinstance(value, cls):
        raise InputTypeError(f"{name} must be a {cls.__name__}{what}, got {type(value).__name__}")
    return value


def callable_(name: str, value):
    """``value`` itself, or InputTypeError unless it can be called."""
    if not callable(value):
        raise InputTypeError(f"{name} must be a function, got {type(value).__name__} {value!r}")
    return value


def point_cloud(name: str, value) -> np.ndarray:
    """``value`` as an (N, 3) float array with N >= 1 and no NaN or inf (positions in m)."""
    p = float_array(name, value)
    if p.ndim != 2 or p.shape[1] != 3:
        raise InputValueError(f"{name} must have shape (N, 3), got shape {p.shape}")
    if p.shape[0] == 0:
        raise InputValueError(f"{name} holds no points")
    if not np.all(np.isfinite(p)):
        raise InputValueError(f"{name} must be finite; it contains NaN or inf")
    return p
