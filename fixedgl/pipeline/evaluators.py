"""Evaluator arithmetic (GL 2.1 section 5.1): Bernstein-Bézier curves and surfaces, as Mesa computes them.

Mesa 22.3 (src/mesa/math/m_eval.c) evaluates in float32: a Horner scheme for points of curves and
surfaces, and a de Casteljau scheme for a surface point together with its two partial derivative
directions when GL_AUTO_NORMAL needs them. The functions below follow the same operations in the
same order, vectorised over the parameter values (every operation is an elementwise float32 one,
as in C, so each result is the float32 number Mesa's loop gives). Parameters are first mapped
from the map's domain to [0, 1] as Mesa does: ``(u - u1) * (1 / (u2 - u1))``.
"""

from __future__ import annotations

from collections import defaultdict

import numpy as np

from fixedgl.pipeline.evaluator_state import Map

F32 = np.float32
ONE = F32(1.0)
# Mesa's inv_tab: 1 / i in float32, the binomial coefficients' divisors.
_INVERSES = [F32(0.0)] + [F32(1.0 / i) for i in range(1, 64)]


def _column(values: np.ndarray) -> np.ndarray:
    return np.asarray(values, dtype=F32).reshape(-1, 1)


def horner_curve(points: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Points of the Bézier curve of ``points`` (order, ..., k) at ``t`` (N, 1) in [0, 1]: (N, k).

    ``points[i]`` may vary with the parameter (shape (N, k)), as in a surface's second pass.
    Mesa's _math_horner_bezier_curve: c(t) = ((C(n,0) s b0 + C(n,1) t b1) s + C(n,2) t^2 b2) s ...
    """
    order = points.shape[0]
    if order < 2:
        return np.broadcast_to(points[0], (t.shape[0], points.shape[-1])).astype(F32)
    bincoeff = F32(order - 1)
    s = ONE - t
    out = s * points[0] + (bincoeff * t) * points[1]
    power = t * t
    for i in range(2, order):
        bincoeff = bincoeff * F32(order - i)
        bincoeff = bincoeff * _INVERSES[i]
        out = s * out + (bincoeff * power) * points[i]
        power = power * t
    return out


def horner_surface(net: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Points of the tensor-product surface of ``net`` (uorder, vorder, k) at (u, v): (N, k).

    As Mesa's _math_horner_bezier_surf: the curve control polygon in the direction of the larger
    order is computed first, then the point on that curve.
    """
    uorder, vorder = net.shape[:2]
    if vorder > uorder:
        if uorder < 2:
            return horner_curve(net[0], v)
        polygon = np.stack([horner_curve(net[:, j], u) for j in range(vorder)])
        return horner_curve(polygon, v)
    if vorder < 2:
        return horner_curve(net[:, 0], u)
    polygon = np.stack([horner_curve(net[i], v) for i in range(uorder)])
    return horner_curve(polygon, u)


def de_casteljau_surface(net: np.ndarray, u: np.ndarray,
                         v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The point and the partial derivative directions (unscaled) at (u, v): three (N, k) arrays.

    Mesa's _math_de_casteljau_surf, step for step (``d[i, j]`` is its DCN(i, j) scratch cell).
    Mesa reads past the control points when an order is 1 (its result is then undefined);
    here a constant direction is evaluated as order 2 with equal points, so its derivative is 0.
    """
    if net.shape[0] == 1:
        net = np.concatenate([net, net], axis=0)
    if net.shape[1] == 1:
        net = np.concatenate([net, net], axis=1)
    uorder, vorder = net.shape[:2]
    us, vs = ONE - u, ONE - v
    low = min(uorder, vorder)
    c = net
    # Mesa's loops also read a few cells no step wrote (stale memory in C) into values no later
    # step uses; they read NaN here, so a result that depended on one would show it.
    unwritten = np.full((u.shape[0], net.shape[-1]), np.nan, dtype=F32)
    d: dict[tuple[int, int], np.ndarray] = defaultdict(lambda: unwritten)

    if low < 3:
        if uorder == vorder:
            du = vs * (c[1, 0] - c[0, 0]) + v * (c[1, 1] - c[0, 1])
            dv = us * (c[0, 1] - c[0, 0]) + u * (c[1, 1] - c[1, 0])
            out = us * (vs * c[0, 0] + v * c[0, 1]) + u * (vs * c[1, 0] + v * c[1, 1])
            return out, du, dv
        if low == uorder:
            d[1, 0] = c[1, 0] - c[0, 0]
            d[0, 0] = us * c[0, 0] + u * c[1, 0]
            for j in range(vorder - 1):
                d[1, j + 1] = c[1, j + 1] - c[0, j + 1]
                d[1, j] = vs * d[1, j] + v * d[1, j + 1]
                d[0, j + 1] = us * c[0, j + 1] + u * c[1, j + 1]
                d[0, j] = vs * d[0, j] + v * d[0, j + 1]
            for h in range(low, vorder - 1):
                for j in range(vorder - h):
                    d[1, j] = vs * d[1, j] + v * d[1, j + 1]
                    d[0, j] = vs * d[0, j] + v * d[0, j + 1]
            return vs * d[0, 0] + v * d[0, 1], vs * d[1, 0] + v * d[1, 1], d[0, 1] - d[0, 0]
        d[0, 1] = c[0, 1] - c[0, 0]
        d[0, 0] = vs * c[0, 0] + v * c[0, 1]
        for i in range(uorder - 1):
            d[i + 1, 1] = c[i + 1, 1] - c[i + 1, 0]
            d[i, 1] = us * d[i, 1] + u * d[i + 1, 1]
            d[i + 1, 0] = vs * c[i + 1, 0] + v * c[i + 1, 1]
            d[i, 0] = us * d[i, 0] + u * d[i + 1, 0]
        for h in range(low, uorder - 1):
            for i in range(uorder - h):
                d[i, 1] = us * d[i, 1] + u * d[i + 1, 1]
                d[i, 0] = us * d[i, 0] + u * d[i + 1, 0]
        return us * d[0, 0] + u * d[1, 0], d[1, 0] - d[0, 0], us * d[0, 1] + u * d[1, 1]

    # First bilinear step, then the bilinear steps until the second last one (both orders >= 3).
    for i in range(uorder - 1):
        d[i, 0] = us * c[i, 0] + u * c[i + 1, 0]
        for j in range(vorder - 1):
            d[i, j + 1] = us * c[i, j + 1] + u * c[i + 1, j + 1]
            d[i, j] = vs * d[i, j] + v * d[i, j + 1]
    for h in range(2, low - 1):
        for i in range(uorder - h):
            d[i, 0] = us * d[i, 0] + u * d[i + 1, 0]
            for j in range(vorder - h):
                d[i, j + 1] = us * d[i, j + 1] + u * d[i + 1, j + 1]
                d[i, j] = vs * d[i, j] + v * d[i, j + 1]
    if uorder == vorder:
        du = vs * (d[1, 0] - d[0, 0]) + v * (d[1, 1] - d[0, 1])
        dv = us * (d[0, 1] - d[0, 0]) + u * (d[1, 1] - d[1, 0])
        out = us * (vs * d[0, 0] + v * d[0, 1]) + u * (vs * d[1, 0] + v * d[1, 1])
        return out, du, dv
    if low == uorder:
        d[2, 0] = d[1, 0] - d[0, 0]
        d[0, 0] = us * d[0, 0] + u * d[1, 0]
        for j in range(vorder - 1):
            d[2, j + 1] = d[1, j + 1] - d[0, j + 1]
            d[2, j] = vs * d[2, j] + v * d[2, j + 1]
            d[0, j + 1] = us * d[0, j + 1] + u * d[1, j + 1]
            d[0, j] = vs * d[0, j] + v * d[0, j + 1]
        for h in range(low, vorder - 1):
            for j in range(vorder - h):
                d[2, j] = vs * d[2, j] + v * d[2, j + 1]
                d[0, j] = vs * d[0, j] + v * d[0, j + 1]
        return vs * d[0, 0] + v * d[0, 1], vs * d[2, 0] + v * d[2, 1], d[0, 1] - d[0, 0]
    d[0, 2] = d[0, 1] - d[0, 0]
    d[0, 0] = vs * d[0, 0] + v * d[0, 1]
    for i in range(uorder - 1):
        d[i + 1, 2] = d[i + 1, 1] - d[i + 1, 0]
        d[i, 2] = us * d[i, 2] + u * d[i + 1, 2]
        d[i + 1, 0] = vs * d[i + 1, 0] + v * d[i + 1, 1]
        d[i, 0] = us * d[i, 0] + u * d[i + 1, 0]
    for h in range(low, uorder - 1):
        for i in range(uorder - h):
            d[i, 2] = us * d[i, 2] + u * d[i + 1, 2]
            d[i, 0] = us * d[i, 0] + u * d[i + 1, 0]
    return us * d[0, 0] + u * d[1, 0], d[1, 0] - d[0, 0], us * d[0, 2] + u * d[1, 2]


def surface_normal(point: np.ndarray, du: np.ndarray, dv: np.ndarray) -> np.ndarray:
    """GL_AUTO_NORMAL's normal: du x dv normalized (N, 3), as Mesa's vbo_exec_do_EvalCoord2f.

    For a rational (4-component) map the derivatives of the projected point are used (up to the
    positive factor 1 / w^2): du' = du w - du_w p. A zero cross product stays zero.
    """
    if point.shape[1] == 4:
        w = point[:, 3:4]
        du = du[:, :3] * w - du[:, 3:4] * point[:, :3]
        dv = dv[:, :3] * w - dv[:, 3:4] * point[:, :3]
    n0 = du[:, 1] * dv[:, 2] - du[:, 2] * dv[:, 1]
    n1 = du[:, 2] * dv[:, 0] - du[:, 0] * dv[:, 2]
    n2 = du[:, 0] * dv[:, 1] - du[:, 1] * dv[:, 0]
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        length = n0 * n0 + n1 * n1 + n2 * n2
        scale = np.where(length != 0, ONE / np.sqrt(length), ONE).astype(F32)
    return np.stack([n0 * scale, n1 * scale, n2 * scale], axis=1)


def _unit(values: np.ndarray, low: float, high: float) -> np.ndarray:
    """Parameters mapped from [low, high] to [0, 1] as Mesa does (float32 throughout)."""
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        scale = ONE / (F32(high) - F32(low))
        return (_column(values) - F32(low)) * scale


def evaluate_curve(bezier: Map, u: np.ndarray) -> np.ndarray:
    """A 1D map at parameters ``u`` (N,): (N, k) float32."""
    with np.errstate(invalid="ignore", over="ignore"):
        return horner_curve(bezier.points, _unit(u, *bezier.domain))


def evaluate_surface(bezier: Map, u: np.ndarray, v: np.ndarray,
                     with_normal: bool = False) -> tuple[np.ndarray, np.ndarray | None]:
    """A 2D map at (u, v) (N,): the points (N, k) and, if ``with_normal``, GL_AUTO_NORMAL's normals."""
    u1, u2, v1, v2 = bezier.domain
    uu, vv = _unit(u, u1, u2), _unit(v, v1, v2)
    with np.errstate(invalid="ignore", over="ignore"):
        if not with_normal:
            return horner_surface(bezier.points, uu, vv), None
        point, du, dv = de_casteljau_surface(bezier.points, uu, vv)
        return point, surface_normal(point, du, dv)


def grid_parameters(start: float, step: float, first: int, last: int) -> np.ndarray:
    """The parameters glEvalMesh visits for i = first .. last: ``start + first * step``, then
    ``step`` added once per point, in float32 (as Mesa's loop accumulates them)."""
    values = []
    with np.errstate(invalid="ignore", over="ignore"):
        value = F32(F32(start) + F32(first) * F32(step))
        for _ in range(max(0, last - first + 1)):
            values.append(value)
            value = F32(value + F32(step))
    return np.array(values, dtype=F32)
