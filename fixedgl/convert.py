"""Python arguments in, GL values out: coercion, GL's integer mappings, query conversions.

PyOpenGL accepts scalars, tuples, lists and numpy arrays; so does fixedgl. A malformed argument
(a string, too few components, a non-number) is a Python error naming the call, not a GL error.
"""

from __future__ import annotations

import ctypes
from collections.abc import Iterable
from typing import Any

import numpy as np

INT32_MAX = 2**31 - 1
INT32_MIN = -(2**31)

# Bits of each GL integer type, for the spec's normalized mappings (GL 2.1, Table 2.9).
SIGNED_BITS = {"b": 8, "s": 16, "i": 32}
UNSIGNED_BITS = {"ub": 8, "us": 16, "ui": 32}


def numeric_array(call: str, value: Any, expected: str = "numbers", count: int | None = None) -> np.ndarray:
    """``value`` as a float64 array, or a TypeError naming ``call`` if it is not made of numbers.

    Sequences, numpy arrays, ctypes arrays and scalars, ``array.array`` are read whole; a ctypes
    pointer (``POINTER(GLfloat)``), as C reads it, for the ``count`` values the call takes.
    """
    if isinstance(value, (str, bytes, bytearray)):
        raise TypeError(f"{call}: expected {expected}, got {value!r}")
    if isinstance(value, ctypes._Pointer) and count is not None:
        if not value:
            raise ValueError(f"{call}: expected {expected}, got a NULL pointer")
        return np.ctypeslib.as_array(value, shape=(count,)).astype(np.float64)
    try:
        array = np.asarray(value)
        if array.dtype.kind not in "biuf":  # strings, None, objects: not numbers
            raise TypeError
        return array.astype(np.float64)
    except (TypeError, ValueError):
        raise TypeError(f"{call}: expected {expected}, got {value!r}") from None


def scalar(call: str, value: Any) -> float:
    """One number (a bool, int, float or 1-element array)."""
    if type(value) is float or type(value) is int:  # the common case, without numpy
        return float(value)
    array = numeric_array(call, value, "a number")
    if array.size != 1:
        raise ValueError(f"{call}: expected one number, got {array.size} values")
    return float(array.reshape(()))


def integer(call: str, value: Any) -> int:
    """One integer; floats are truncated towards zero as a C call would."""
    return int(scalar(call, value))


def vector(call: str, value: Any, count: int) -> tuple[float, ...]:
    """``count`` numbers from a scalar (``count == 1``) or a sequence of at least ``count``.

    As in C, where a pointer is read for as many values as the parameter has, longer sequences are
    accepted and only the first ``count`` values are read; shorter ones are an error.
    """
    array = numeric_array(call, value, f"{count} numbers", count).reshape(-1)
    if array.size < count:
        raise ValueError(f"{call}: expected {count} value{'s' * (count > 1)}, got {array.size}")
    return tuple(float(v) for v in array[:count])


def components(call: str, args: tuple[Any, ...], size: int, vector_form: bool) -> tuple[float, ...]:
    """The ``size`` numbers of a per-vertex call: given one by one (``glVertex3f(x, y, z)``) or,
    for its ``v`` form, as one sequence (``glVertex3fv(v)``)."""
    if vector_form:
        if len(args) != 1:
            raise TypeError(f"{call} takes one sequence of {size} values, got {len(args)} arguments")
        return vector(call, args[0], size)
    if len(args) != size:
        raise TypeError(f"{call} takes {size} arguments, got {len(args)}")
    return tuple(scalar(call, a) for a in args)


def matrix(call: str, value: Any) -> np.ndarray:
    """A 4x4 matrix from 16 numbers in GL's column-major order, as a row-major float64 array."""
    array = numeric_array(call, value, "16 numbers", 16).reshape(-1)
    if array.size != 16:
        raise ValueError(f"{call}: expected 16 values (a 4x4 matrix), got {array.size}")
    return array.reshape(4, 4).T.copy()


def named(value: Any, choices: Iterable[int]) -> int:
    """The named GL constant among ``choices`` equal to ``value`` (state stores named enums)."""
    return next(c for c in choices if c == value)


def normalized_signed(values: tuple[float, ...], bits: int) -> tuple[float, ...]:
    """GL's signed-integer to float mapping ``(2c + 1) / (2^b - 1)`` (color and normal components)."""
    scale = float(2**bits - 1)
    return tuple((2.0 * v + 1.0) / scale for v in values)


def normalized_unsigned(values: tuple[float, ...], bits: int) -> tuple[float, ...]:
    """GL's unsigned-integer to float mapping ``c / (2^b - 1)``."""
    scale = float(2**bits - 1)
    return tuple(v / scale for v in values)


def check_integer_range(call: str, values: tuple[float, ...], kind: str) -> None:
    """Reject integers that do not fit the GL type named by ``kind`` (b, s, i, ub, us, ui)."""
    bits = SIGNED_BITS.get(kind) or UNSIGNED_BITS[kind]
    low, high = (-(2 ** (bits - 1)), 2 ** (bits - 1) - 1) if kind in SIGNED_BITS else (0, 2**bits - 1)
    for v in values:
        if v != int(v) or not low <= v <= high:
            raise ValueError(f"{call}: {v!r} is not a GL{kind} value (range {low}..{high})")


# --- float state read back as integers -------------------------------------------------------
# Mesa 22.3 converts in C: FLOAT_TO_INT for colors, normals and matrices, (GLint) truncation for
# light positions and spot parameters, IROUND for shininess and color indexes. Out of range, the
# x86 truncating conversion gives INT32_MIN, IROUND's lroundf the low bits of a 64-bit result;
# fixedgl reproduces both so queries agree exactly.


def _to_int32(values: np.ndarray) -> np.ndarray:
    """Truncate to int32, Mesa-style; ``values`` were computed from the float32 state."""
    out = np.full(values.shape, INT32_MIN, dtype=np.int64)
    ok = np.isfinite(values) & (values > INT32_MIN - 1.0) & (values < INT32_MAX + 1.0)
    out[ok] = np.trunc(values[ok]).astype(np.int64)
    return out.astype(np.int32)


def _as_gl_float(values: Any) -> np.ndarray:
    """The value GL holds: Mesa stores this state as float32, and converts from that."""
    with np.errstate(over="ignore"):  # beyond float32's range GL holds infinity
        return np.asarray(values, dtype=np.float64).astype(np.float32).astype(np.float64)


def as_gl_float(value: float) -> float:
    """One parameter as GL receives it (float32): range checks are made on this value."""
    with np.errstate(over="ignore"):
        return float(np.float32(value))


def float_to_int_mapped(values: Any) -> np.ndarray:
    """Colors and normals as integers: 1.0 maps to the largest int, -1.0 to ``-(2^31 - 1)``."""
    return _to_int32(_as_gl_float(values) * float(INT32_MAX))


def float_to_int_truncated(values: Any) -> np.ndarray:
    return _to_int32(_as_gl_float(values))


def float_to_int_rounded(values: Any) -> np.ndarray:
    """Round half away from zero (Mesa's IROUND, ``(int) lroundf(f)``). Out of the int range the
    64-bit result keeps its low 32 bits (3e9 reads as -1294967296); beyond the 64-bit range and
    for NaN, lroundf's LONG_MIN keeps 0."""
    v = _as_gl_float(values)
    rounded = np.sign(v) * np.floor(np.abs(v) + 0.5)
    out = np.zeros(v.shape, dtype=np.int64)
    ok = np.isfinite(rounded) & (np.abs(rounded) < 2.0**63)
    out[ok] = rounded[ok].astype(np.int64)
    return out.astype(np.int32)  # numpy keeps the low 32 bits, as C's (int) does


def integer_to_int(values: Any) -> np.ndarray:
    """Integer state (GLint and GLuint values kept as Python ints: stencil and index masks, clear
    values) read exactly; GLuint values above the largest int read as it (Mesa's TYPE_UINT)."""
    return np.minimum(np.trunc(np.asarray(values, dtype=np.float64)), INT32_MAX).astype(np.int32)


def clamp(value: float, low: float, high: float) -> float:
    """``value`` clamped to [low, high] as Mesa's CLAMP macro does it: NaN becomes ``low``."""
    return (high if value > high else value) if value > low else low


def to_gl_uint_bits(value: float) -> int:
    """A float stored into a 32-bit integer as Mesa's C cast does on x86-64: truncated through a
    64-bit integer, the low 32 bits kept (NaN, infinities and values beyond 2^63 give 0), returned
    as the signed GLint that holds them."""
    if not np.isfinite(value) or abs(value) >= 2.0**63:
        return 0
    bits = int(value) & 0xFFFFFFFF
    return bits - (1 << 32) if bits >> 31 else bits


def enum_from_float(value: float) -> int | None:
    """An enum passed as a float parameter, truncated as Mesa's ``(GLenum) (GLint)`` cast does
    (None for NaN and infinities, which name no enum)."""
    return int(value) if np.isfinite(value) else None
