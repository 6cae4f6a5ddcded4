"""Vectorizable float32 ``pow`` for the fused kernels (:mod:`fixedgl.lighting.fused`).

LLVM turns a loop that calls libm's ``powf`` into a scalar call per lane; these polynomial forms
(Cephes' ``log2f`` and ``exp2f``, 1-2 ulp each) are plain arithmetic on the float's bits, so the
loop around them vectorizes. They serve the two powers of the lighting equation, the spot
exponent and the shininess, whose bases lie in [0, 1] for unit normals and whose exponents are
in [0, 128]; bases above 1 (an unnormalized normal) work too, and results are capped at
``CONTRIBUTION_LIMIT`` as everywhere else.

Measured against float64 ``x ** e`` over bases in [0, 4] and exponents in [0, 128]
(``tests/test_fused.py``): relative error below 1e-6 for results above 1e-30.
"""

from __future__ import annotations

import math

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic

from fixedgl.lighting.result import CONTRIBUTION_LIMIT

F32 = np.float32
SQRT_HALF = F32(0.70710678)
LOG2_E = F32(1.4426950408889634)
SMALLEST_NORMAL = F32(1.17549435e-38)
# exp2 of anything above this is capped: 2^59.79 ~ CONTRIBUTION_LIMIT.
LOG2_LIMIT = F32(math.log2(CONTRIBUTION_LIMIT))
# Powers below 2^-50 (1e-15) are flushed to 0: they cannot reach a color (the kernels keep
# colors below 1e4), and a product of two of them would be a float32 denormal, which costs the
# vector unit a microcode assist on every operation it takes part in.
FLUSH_LOG2 = F32(-50.0)


_I32 = ir.IntType(32)


@intrinsic
def split_exponent(typingctx, x):
    """``(e, m)`` with ``x = m 2^e``, ``m`` in [0.5, 1), for a normal float32 ``x > 0``: the
    exponent field and the mantissa bits, in 32-bit integer arithmetic (so it vectorizes at the
    float32 width)."""
    if x != types.float32:
        return None

    def codegen(context, builder, signature, args):
        bits = builder.bitcast(args[0], _I32)
        field = builder.and_(builder.lshr(bits, ir.Constant(_I32, 23)), ir.Constant(_I32, 0xFF))
        exponent = builder.sitofp(builder.sub(field, ir.Constant(_I32, 126)), ir.FloatType())
        mantissa_bits = builder.or_(builder.and_(bits, ir.Constant(_I32, 0x807FFFFF)),
                                    ir.Constant(_I32, 0x3F000000))
        mantissa = builder.bitcast(mantissa_bits, ir.FloatType())
        return context.make_tuple(builder, signature.return_type, (exponent, mantissa))

    return types.UniTuple(types.float32, 2)(types.float32), codegen


@intrinsic
def scale_by_power_of_two(typingctx, p, k):
    """``p 2^k`` for float32 ``p`` and an integral float32 ``k`` in [-126, 127]."""
    if p != types.float32 or k != types.float32:
        return None

    def codegen(context, builder, signature, args):
        whole = builder.fptosi(args[1], _I32)
        bits = builder.shl(builder.add(whole, ir.Constant(_I32, 127)), ir.Constant(_I32, 23))
        return builder.fmul(args[0], builder.bitcast(bits, ir.FloatType()))

    return types.float32(types.float32, types.float32), codegen


@njit(inline="always", fastmath={"contract"}, error_model="numpy")
def log2_positive(x):
    """log2 of a float32 ``x > 0`` (denormals included); the caller handles 0."""
    small = x < SMALLEST_NORMAL
    x = x * F32(16777216.0) if small else x  # 2^24 lifts a denormal into the normal range
    exponent, m = split_exponent(x)
    exponent = exponent - F32(24) if small else exponent
    if m < SQRT_HALF:
        exponent -= F32(1)
        f = m + m - F32(1)
    else:
        f = m - F32(1)
    z = f * f
    p = F32(7.0376836292e-2)
    p = p * f - F32(1.1514610310e-1)
    p = p * f + F32(1.1676998740e-1)
    p = p * f - F32(1.2420140846e-1)
    p = p * f + F32(1.4249322787e-1)
    p = p * f - F32(1.6668057665e-1)
    p = p * f + F32(2.0000714765e-1)
    p = p * f - F32(2.4999993993e-1)
    p = p * f + F32(3.3333331174e-1)
    natural = f + (p * f * z - F32(0.5) * z)  # ln(m), relative error ~1 ulp
    return exponent + natural * LOG2_E


@njit(inline="always", fastmath={"contract"}, error_model="numpy")
def exp2_capped(t):
    """2^t for float32 ``t``, capped at ``CONTRIBUTION_LIMIT``; 0 below 2^-50."""
    capped = min(t, LOG2_LIMIT)
    clamped = max(capped, FLUSH_LOG2)
    whole = np.floor(clamped + F32(0.5))
    f = clamped - whole  # in [-0.5, 0.5]
    p = F32(1.535336188319500e-4)
    p = p * f + F32(1.339887440266574e-3)
    p = p * f + F32(9.618437357674640e-3)
    p = p * f + F32(5.550332471162809e-2)
    p = p * f + F32(2.402264791363012e-1)
    p = p * f + F32(6.931472028550421e-1)
    p = p * f + F32(1.0)
    return scale_by_power_of_two(p, whole) if capped > FLUSH_LOG2 else F32(0.0)


@njit(inline="always", fastmath={"contract"}, error_model="numpy")
def power(base, exponent):
    """``base ** exponent`` for float32 ``base >= 0`` and a finite ``exponent >= 0``, capped at
    ``CONTRIBUTION_LIMIT`` and flushed to 0 below 2^-50; ``0 ** 0 = 1`` as the GL equation
    needs."""
    if base > F32(0):
        return exp2_capped(exponent * log2_positive(base))
    return F32(1.0) if exponent == F32(0) else F32(0.0)
