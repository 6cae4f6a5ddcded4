"""Vectorizable float32 ``pow`` for the fused kernels (:mod:`fixedgl.lighting.fused`).

LLVM turns a loop that calls libm's ``powf`` into a scalar call per lane; these polynomial forms
(Cephes' ``log2f`` and ``exp2f``, 1-2 ulp each) are plain arithmetic on the float's bits, so the
loop around them vectorizes. They serve the two powers of the lighting equation, the spot
exponent and the shininess, whose bases lie in [0, 1] for unit normals and whose exponents are
in [0, 128]; bases above 1 (an unnormalized normal) work too, and results are capped at
``CONTRIBUTION_LIMIT`` as everywhere else. Where a power multiplies other factors the kernels
take its log2 (``log2_power_near_one``, ``log2_power_wide``) and exponentiate the sum of the
factors' log2 once (``scaled_exp2``): a power beyond the cap (or float32) times a spot factor
below its reciprocal is then their product, and only that product is capped.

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


# The constants of the polynomials, as one array the kernels read at run time (see
# ``power_constants``): as compile-time constants, LLVM rematerializes every one of them from
# the constant pool in every iteration of a large vectorized loop (two instructions each).
_LOG_POLYNOMIAL = (7.0376836292e-2, -1.1514610310e-1, 1.1676998740e-1, -1.2420140846e-1,
                   1.4249322787e-1, -1.6668057665e-1, 2.0000714765e-1, -2.4999993993e-1,
                   3.3333331174e-1)  # Cephes logf: ln(1 + f) = f - f^2/2 + f^3 P(f)
_EXP2_POLYNOMIAL = (1.535336188319500e-4, 1.339887440266574e-3, 9.618437357674640e-3,
                    5.550332471162809e-2, 2.402264791363012e-1, 6.931472028550421e-1, 1.0)  # exp2f
# ``scaled_exp2`` takes mantissas down to 1/4: 2^t is capped this much higher, and the product then.
SCALED_LOG2_LIMIT = F32(LOG2_LIMIT + 2)
POWER_CONSTANTS = np.array(_LOG_POLYNOMIAL + _EXP2_POLYNOMIAL
                           + (SQRT_HALF, LOG2_E, LOG2_LIMIT, FLUSH_LOG2, SMALLEST_NORMAL, 0.5, 1.0,
                              SCALED_LOG2_LIMIT, CONTRIBUTION_LIMIT),
                           dtype=np.float32)


@njit(inline="always", error_model="numpy")
def power_constants(array):
    """The tuple ``power`` takes, from ``POWER_CONSTANTS`` passed in as an array."""
    return (array[0], array[1], array[2], array[3], array[4], array[5], array[6], array[7], array[8],
            array[9], array[10], array[11], array[12], array[13], array[14], array[15],
            array[16], array[17], array[18], array[19], array[20], array[21], array[22], array[23],
            array[24])


@njit(inline="always", fastmath={"contract"}, error_model="numpy")
def log2_normal(x, offset, k):
    """log2 of a normal float32 ``x > 0``; ``k`` from ``power_constants``.

    ``offset`` is ``x - 1`` known more accurately than ``x`` itself (or just ``x - 1``): in
    [sqrt(1/2), sqrt(2)) the logarithm is a polynomial in it, so ``x^s`` near 1, where a large
    ``s`` multiplies every rounding of ``x``, is as accurate as the offset."""
    exponent, fraction = log2_parts(x, offset, k)
    return exponent + fraction


@njit(inline="always", fastmath={"contract"}, error_model="numpy")
def log2_parts(x, offset, k):
    """``log2_normal`` as (integral exponent, fraction in [-1/2, 1/2]): their float32 sum loses
    the fraction's low bits when the exponent is large, which a steep power multiplies."""
    exponent, m = split_exponent(x)
    low = m < k[16]  # below sqrt(1/2): take m in [sqrt(1/2), sqrt(2)) instead
    exponent = exponent - k[22] if low else exponent
    f = (m + m if low else m) - k[22]
    near_one = exponent == F32(0)
    f = offset if near_one else f
    z = f * f
    p = ((((((((k[0] * f + k[1]) * f + k[2]) * f + k[3]) * f + k[4]) * f + k[5]) * f + k[6]) * f
          + k[7]) * f + k[8])
    natural = f + (p * f * z - k[21] * z)  # ln(1 + f), relative error ~1 ulp
    return exponent, natural * k[17]


@njit(inline="always", fastmath={"contract"}, error_model="numpy")
def exp2_capped(t, k):
    """2^t for float32 ``t``, capped at ``CONTRIBUTION_LIMIT``; 0 below 2^-50."""
    return exp2_below(t, k[18], k)


@njit(inline="always", fastmath={"contract"}, error_model="numpy")
def scaled_exp2(m, t, k):
    """``m 2^t`` for ``m`` in [1/4, 1] (mantissas of other factors, from ``split_exponent``) and
    float32 ``t`` (a sum of log2 and exponents, -inf for a zero factor), capped at
    ``CONTRIBUTION_LIMIT``; 0 where ``2^t`` is below 2^-50."""
    return min(m * exp2_below(t, k[23], k), k[24])


@njit(inline="always", fastmath={"contract"}, error_model="numpy")
def exp2_below(t, upper, k):
    """2^t for float32 ``t``, capped at ``2^upper`` (``upper`` at most 126); 0 below 2^-50."""
    capped = min(t, upper)
    clamped = max(capped, k[19])
    whole = np.floor(clamped + k[21])
    return exp2_parts(clamped - whole, whole, k) if capped > k[19] else F32(0.0)


@njit(inline="always", fastmath={"contract"}, error_model="numpy")
def exp2_parts(f, whole, k):
    """``2^(whole + f)`` for float32 ``f`` in [-1/2, 1/2] and an integral ``whole`` in [-126, 127]."""
    p = (((((k[9] * f + k[10]) * f + k[11]) * f + k[12]) * f + k[13]) * f + k[14]) * f + k[15]
    return scale_by_power_of_two(p, whole)


@njit(inline="always", fastmath={"contract"}, error_model="numpy")
def scaled_exp2_wide(m, t, k):
    """``scaled_exp2`` of a float64 ``t``: a sum of log2 whose terms are large (steep powers of
    bases far from 1) keeps its fraction to float32 accuracy."""
    capped = min(t, np.float64(k[23]))
    clamped = max(capped, np.float64(k[19]))
    whole = np.floor(clamped + 0.5)
    value = exp2_parts(np.float32(clamped - whole), np.float32(whole), k)
    return min(m * value, k[24]) if capped > k[19] else F32(0.0)


@njit(inline="always", fastmath={"contract"}, error_model="numpy")
def power(base, exponent, k):
    """``base ** exponent`` for float32 ``base >= 0`` and a finite ``exponent >= 0``, capped at
    ``CONTRIBUTION_LIMIT`` and flushed to 0 below 2^-50 (1e-15); ``0 ** 0 = 1`` as the GL equation
    needs. ``k`` is ``power_constants(POWER_CONSTANTS)``, read once before the loop.

    A denormal base (below 1.2e-38) is taken as the smallest normal float: its power is below
    2^-50 for every exponent above 0.4, and so is flushed either way."""
    return power_near_one(base, base - k[22], exponent, k)


@njit(inline="always", fastmath={"contract"}, error_model="numpy")
def power_near_one(base, offset, exponent, k):
    """``power`` given also ``offset = base - 1`` to more accuracy than ``base`` has (a cosine
    near 1 from ``1 - |a - b|^2 / 2``, say)."""
    return exp2_capped(log2_power_near_one(base, offset, exponent, k), k)


@njit(inline="always", fastmath={"contract"}, error_model="numpy")
def log2_power_wide(base, offset, exponent, k):
    """``log2_power_near_one`` as float64, the exponent and fraction of log2 added and multiplied
    there: ``(n . h)^128`` of a normal of length 20 is 2^553, and float32 would keep 2^-17 of its
    log2 (an error of 2e-5 in the power, and in its product with a spot factor near 2^-553)."""
    if base > F32(0):
        exponent_, fraction = log2_parts(max(base, k[20]), offset, k)
        return np.float64(exponent) * (np.float64(exponent_) + np.float64(fraction))
    return 0.0 if exponent == F32(0) else -np.inf


@njit(inline="always", fastmath={"contract"}, error_model="numpy")
def log2_power_near_one(base, offset, exponent, k):
    """log2 of ``base ** exponent`` (float32 ``base >= 0``, finite ``exponent >= 0``) without
    forming the power, given also ``offset = base - 1`` (see ``power_near_one``): 0 for
    ``0 ** 0 = 1``, -inf for any other power of 0; a denormal base is taken as the smallest
    normal float, as in ``power``."""
    if base > F32(0):
        return exponent * log2_normal(max(base, k[20]), offset, k)
    return F32(0.0) if exponent == F32(0) else F32(-np.inf)


@intrinsic
def prefer_wide_vectors(typingctx):
    """Let LLVM vectorize the calling function at the machine's full vector width.

    LLVM's x86 tuning prefers 256-bit vectors on AVX-512 machines (clang's
    ``-mprefer-vector-width``); these kernels are arithmetic-bound and run about 1.5x faster at
    512 bits. The function attribute says so for the one function that calls this (llvmlite
    lists no string attributes, hence ``set.add``); elsewhere it changes nothing."""

    def codegen(context, builder, signature, args):
        set.add(builder.function.attributes, '"prefer-vector-width"="512"')
        return context.get_dummy_value()

    return types.none(), codegen
