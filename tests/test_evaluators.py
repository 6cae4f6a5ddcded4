"""Evaluators beyond what the Mesa scenes compare: the arithmetic against the spec's Bernstein
formulas, PyOpenGL's argument forms and return shapes, malformed Python arguments, error
checking on, display lists keeping the points of any buffer type, and hostile input.

Expected values come from GL 2.1 section 5.1 (the Bernstein polynomials, the normal
du x dv / |du x dv|), computed here in float64.
"""

from __future__ import annotations

import ctypes
import math

import numpy as np
import pytest

import fixedgl
from fixedgl import GL
from fixedgl.pipeline import evaluators as ev
from fixedgl.pipeline.evaluator_state import Map


def bernstein_curve(points: np.ndarray, t: np.ndarray) -> np.ndarray:
    """GL 2.1 eq. 5.1: sum_i B_i^n(t) R_i, in float64."""
    n = len(points) - 1
    t = np.asarray(t, dtype=np.float64)[:, None]
    return sum(math.comb(n, i) * t**i * (1 - t) ** (n - i) * points[i].astype(np.float64)
               for i in range(n + 1))


def bernstein_surface(net: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    n, m = net.shape[0] - 1, net.shape[1] - 1
    u = np.asarray(u, np.float64)[:, None]
    v = np.asarray(v, np.float64)[:, None]
    return sum(math.comb(n, i) * u**i * (1 - u) ** (n - i) * math.comb(m, j) * v**j * (1 - v) ** (m - j)
               * net[i, j].astype(np.float64) for i in range(n + 1) for j in range(m + 1))


def partials(net: np.ndarray, u: np.ndarray, v: np.ndarray, h: float = 1e-6) -> tuple[np.ndarray, np.ndarray]:
    """dp/du and dp/dv of the float64 surface, by central differences."""
    du = (bernstein_surface(net, u + h, v) - bernstein_surface(net, u - h, v)) / (2 * h)
    dv = (bernstein_surface(net, u, v + h) - bernstein_surface(net, u, v - h)) / (2 * h)
    return du, dv


RNG = np.random.default_rng(7)
PARAMS = np.linspace(0.0, 1.0, 11, dtype=np.float32)


@pytest.mark.parametrize("order", [1, 2, 3, 4, 7, 12])
def test_horner_curve_is_the_bernstein_curve(order: int) -> None:
    points = RNG.uniform(-2, 2, (order, 3)).astype(np.float32)
    got = ev.evaluate_curve(Map.make(points, (0.0, 1.0)), PARAMS)
    assert got.dtype == np.float32
    np.testing.assert_allclose(got, bernstein_curve(points, PARAMS), atol=2e-5 * order)


def test_curve_domain_is_mapped_to_unit_interval() -> None:
    points = RNG.uniform(-2, 2, (4, 2)).astype(np.float32)
    u = np.array([-3.0, -1.0, 0.5, 2.0], np.float32)
    got = ev.evaluate_curve(Map.make(points, (-1.0, 2.0)), u)
    np.testing.assert_allclose(got, bernstein_curve(points, (u + 1.0) / 3.0), atol=1e-4)


ORDERS = [(u, v) for u in (1, 2, 3, 4, 5, 6) for v in (1, 2, 3, 4, 5)]


@pytest.mark.parametrize(("uorder", "vorder"), ORDERS)
def test_surface_points_both_schemes(uorder: int, vorder: int) -> None:
    net = RNG.uniform(-1, 1, (uorder, vorder, 3)).astype(np.float32)
    u, v = np.meshgrid(PARAMS, PARAMS[::-1])
    u, v = u.reshape(-1), v.reshape(-1)
    expected = bernstein_surface(net, u, v)
    horner, _ = ev.evaluate_surface(Map.make(net, (0.0, 1.0, 0.0, 1.0)), u, v)
    casteljau, normals = ev.evaluate_surface(Map.make(net, (0.0, 1.0, 0.0, 1.0)), u, v, with_normal=True)
    np.testing.assert_allclose(horner, expected, atol=1e-5)
    np.testing.assert_allclose(casteljau, expected, atol=1e-5)
    assert np.isfinite(normals).all()  # no unwritten scratch cell reaches a result


@pytest.mark.parametrize(("uorder", "vorder"), [(u, v) for u, v in ORDERS if u > 1 and v > 1])
def test_auto_normal_is_the_normalized_cross_product_of_the_partials(uorder: int, vorder: int) -> None:
    net = RNG.uniform(-1, 1, (uorder, vorder, 3)).astype(np.float32)
    u = RNG.uniform(0.05, 0.95, 20).astype(np.float32)
    v = RNG.uniform(0.05, 0.95, 20).astype(np.float32)
    _, normals = ev.evaluate_surface(Map.make(net, (0.0, 1.0, 0.0, 1.0)), u, v, with_normal=True)
    du, dv = partials(net, u.astype(np.float64), v.astype(np.float64))
    cross = np.cross(du, dv)
    lengths = np.linalg.norm(cross, axis=1)
    usable = lengths > 1e-2  # where the surface is not nearly singular
    expected = cross[usable] / lengths[usable, None]
    np.testing.assert_allclose(normals[usable], expected, atol=2e-3)


def test_rational_auto_normal_is_the_normal_of_the_projected_surface() -> None:
    net = RNG.uniform(-1, 1, (3, 4, 3)).astype(np.float32)
    w = RNG.uniform(0.5, 2.0, (3, 4, 1)).astype(np.float32)
    homogeneous = np.concatenate([net * w, w], axis=2)
    u = RNG.uniform(0.1, 0.9, 10).astype(np.float32)
    v = RNG.uniform(0.1, 0.9, 10).astype(np.float32)
    points, normals = ev.evaluate_surface(Map.make(homogeneous, (0.0, 1.0, 0.0, 1.0)), u, v, with_normal=True)

    def projected(uu: np.ndarray, vv: np.ndarray) -> np.ndarray:
        p = bernstein_surface(homogeneous, uu, vv)
        return p[:, :3] / p[:, 3:]

    h = 1e-6
    u64, v64 = u.astype(np.float64), v.astype(np.float64)
    du = (projected(u64 + h, v64) - projected(u64 - h, v64)) / (2 * h)
    dv = (projected(u64, v64 + h) - projected(u64, v64 - h)) / (2 * h)
    cross = np.cross(du, dv)
    np.testing.assert_allclose(normals, cross / np.linalg.norm(cross, axis=1)[:, None], atol=2e-3)
    np.testing.assert_allclose(points, bernstein_surface(homogeneous, u64, v64), atol=1e-5)


def test_order_one_direction_has_no_derivative() -> None:
    """Mesa's result is undefined there (it reads past the points); fixedgl's normal is zero."""
    net = RNG.uniform(-1, 1, (1, 3, 3)).astype(np.float32)
    _, normals = ev.evaluate_surface(Map.make(net, (0.0, 1.0, 0.0, 1.0)), PARAMS, PARAMS, with_normal=True)
    assert np.all(normals == 0.0)


def test_grid_parameters_accumulate_in_float32() -> None:
    got = ev.grid_parameters(0.0, float(np.float32(0.1)), 0, 10)
    expected = [np.float32(0.0)]
    for _ in range(10):
        expected.append(np.float32(expected[-1] + np.float32(0.1)))
    assert got.dtype == np.float32
    assert got.tolist() == [float(x) for x in expected]
    assert ev.grid_parameters(0.0, 0.1, 3, 2).size == 0


# --- PyOpenGL's argument forms and return shapes -------------------------------------------------

CURVE = [[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [2.0, 0.0, 1.0]]


@pytest.mark.parametrize("form", ["list", "tuple", "numpy64", "ctypes"])
def test_map1_accepts_pyopengl_sequences(form: str) -> None:
    if form == "ctypes":
        points = ((ctypes.c_float * 3) * 3)(*[(ctypes.c_float * 3)(*p) for p in CURVE])
    elif form == "tuple":
        points = tuple(tuple(p) for p in CURVE)
    elif form == "numpy64":
        points = np.array(CURVE)
    else:
        points = CURVE
    GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0.0, 1.0, points)
    np.testing.assert_array_equal(GL.glGetMapfv(GL.GL_MAP1_VERTEX_3, GL.GL_COEFF), np.ravel(CURVE))
    assert GL.glGetMapiv(GL.GL_MAP1_VERTEX_3, GL.GL_ORDER) == 3


def test_map_c_form_reads_with_strides() -> None:
    flat = np.arange(20, dtype=np.float64)
    GL.glMap1d(GL.GL_MAP1_TEXTURE_COORD_2, -1.0, 1.0, 5, 3, flat)
    coeff = GL.glGetMapdv(GL.GL_MAP1_TEXTURE_COORD_2, GL.GL_COEFF)
    np.testing.assert_array_equal(coeff, [0, 1, 5, 6, 10, 11])
    GL.glMap2f(GL.GL_MAP2_NORMAL, 0.0, 1.0, 10, 2, 0.0, 1.0, 4, 2, flat)
    np.testing.assert_array_equal(GL.glGetMapfv(GL.GL_MAP2_NORMAL, GL.GL_COEFF),
                                  [0, 1, 2, 4, 5, 6, 10, 11, 12, 14, 15, 16])
    np.testing.assert_array_equal(GL.glGetMapiv(GL.GL_MAP2_NORMAL, GL.GL_ORDER), [2, 2])


def test_get_map_return_shapes() -> None:
    order = GL.glGetMapiv(GL.GL_MAP1_COLOR_4, GL.GL_ORDER)
    assert isinstance(order, np.int32) and order == 1
    domain = GL.glGetMapdv(GL.GL_MAP2_COLOR_4, GL.GL_DOMAIN)
    assert domain.dtype == np.float64 and domain.tolist() == [0.0, 1.0, 0.0, 1.0]
    coeff = GL.glGetMapfv(GL.GL_MAP2_COLOR_4, GL.GL_COEFF)
    assert coeff.dtype == np.float32 and coeff.tolist() == [1.0, 1.0, 1.0, 1.0]


@pytest.mark.parametrize("buffer", ["numpy", "ctypes", "list"])
def test_get_map_fills_the_output_as_pyopengl(buffer: str) -> None:
    out = {"numpy": np.zeros(4, np.float32), "ctypes": (ctypes.c_float * 4)(), "list": [0.0] * 4}[buffer]
    assert GL.glGetMapfv(GL.GL_MAP2_VERTEX_3, GL.GL_DOMAIN, out) is None
    assert list(out) == [0.0, 1.0, 0.0, 1.0]
    ints = (ctypes.c_int * 2)()
    assert GL.glGetMapiv(GL.GL_MAP2_VERTEX_3, GL.GL_ORDER, ints) is None
    assert list(ints) == [1, 1]


@pytest.mark.parametrize(("call", "error"), [
    (lambda: GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0.0, 1.0, "points"), TypeError),
    (lambda: GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0.0, 1.0, [0.0, 1.0, 2.0]), ValueError),  # not (order, stride)
    (lambda: GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0.0, 1.0), TypeError),
    (lambda: GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 4, [0.0] * 5), ValueError),  # too few values
    (lambda: GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, [[0.0, 1.0, 2.0]]), ValueError),
    (lambda: GL.glMap2f(GL.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0), TypeError),
    (lambda: GL.glMapGrid1f(None, 0.0, 1.0), TypeError),
    (lambda: GL.glEvalCoord2fv([0.5]), ValueError),
    (lambda: GL.glEvalCoord1f("u"), TypeError),
    (lambda: GL.glGetMapfv(GL.GL_MAP1_VERTEX_3, GL.GL_COEFF, np.zeros(2, np.float32)), ValueError),
])
def test_malformed_arguments_raise_python_errors_naming_the_call(call, error) -> None:
    with pytest.raises(error, match="gl"):
        call()
    assert GL.glGetMapiv(GL.GL_MAP1_VERTEX_3, GL.GL_ORDER) == 1  # nothing changed


@pytest.mark.parametrize(("call", "code"), [
    (lambda: GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0.0, 1.0, np.zeros((31, 3))), GL.GL_INVALID_VALUE),
    (lambda: GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 10**12, [0.0] * 3), GL.GL_INVALID_VALUE),
    (lambda: GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0.0, 1.0, 3, 2, None), GL.GL_INVALID_VALUE),
    (lambda: GL.glMap2f(0x1234, 0.0, 1.0, 0.0, 1.0, np.zeros((2, 2, 3))), GL.GL_INVALID_ENUM),
    (lambda: GL.glMapGrid2d(1, 0.0, 1.0, -(10**12), 0.0, 1.0), GL.GL_INVALID_VALUE),
    (lambda: GL.glEvalMesh2(GL.GL_POINTS, 0, 1, 0, 1), GL.GL_INVALID_ENUM),
    (lambda: GL.glGetMapfv(GL.GL_MAP1_VERTEX_3, GL.GL_MAP1_VERTEX_3), GL.GL_INVALID_ENUM),
])
def test_gl_errors_raise_gl_error_with_checking_on(call, code) -> None:
    with pytest.raises(fixedgl.GLError) as raised:
        call()
    assert raised.value.err == code
    assert GL.glGetMapiv(GL.GL_MAP1_VERTEX_3, GL.GL_ORDER) == 1


# --- display lists ---------------------------------------------------------------------------------

def test_list_keeps_points_of_every_buffer_type_as_at_compile_time() -> None:
    array = np.array(CURVE, np.float32)
    raw = (ctypes.c_double * 9)(*np.ravel(CURVE))
    name = GL.glGenLists(1)
    GL.glNewList(name, GL.GL_COMPILE)
    GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0.0, 1.0, array)
    GL.glMap1d(GL.GL_MAP1_NORMAL, 0.0, 2.0, 3, 3, raw)
    GL.glEndList()
    array[:] = 9.0
    for i in range(9):
        raw[i] = 9.0
    GL.glCallList(name)
    np.testing.assert_array_equal(GL.glGetMapfv(GL.GL_MAP1_VERTEX_3, GL.GL_COEFF), np.ravel(CURVE))
    np.testing.assert_array_equal(GL.glGetMapfv(GL.GL_MAP1_NORMAL, GL.GL_COEFF), np.ravel(CURVE))


def test_malformed_map_in_a_list_raises_at_compile_time() -> None:
    name = GL.glGenLists(1)
    GL.glNewList(name, GL.GL_COMPILE)
    with pytest.raises(TypeError):
        GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0.0, 1.0, "points")
    GL.glEndList()


# --- evaluation ------------------------------------------------------------------------------------

def test_eval_coord_does_not_change_current_values() -> None:
    GL.glMap1f(GL.GL_MAP1_VERTEX_3, 0.0, 1.0, CURVE)
    GL.glMap1f(GL.GL_MAP1_COLOR_4, 0.0, 1.0, [[1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0]])
    GL.glMap1f(GL.GL_MAP1_NORMAL, 0.0, 1.0, [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    for cap in (GL.GL_MAP1_VERTEX_3, GL.GL_MAP1_COLOR_4, GL.GL_MAP1_NORMAL):
        GL.glEnable(cap)
    GL.glColor4f(0.25, 0.5, 0.75, 1.0)
    before = fixedgl.current_context().current
    GL.glBegin(GL.GL_POINTS)
    GL.glEvalCoord1f(0.5)
    GL.glEnd()
    GL.glEvalMesh1(GL.GL_LINE, 0, 1)
    assert fixedgl.current_context().current == before


def test_hostile_values_do_not_raise() -> None:
    GL.glMap2f(GL.GL_MAP2_VERTEX_4, math.nan, 1.0, -math.inf, math.inf, np.full((3, 3, 4), math.nan))
    GL.glMap2f(GL.GL_MAP2_COLOR_4, 0.0, 1.0, 0.0, 1.0, np.full((2, 2, 4), 1e39))  # beyond float32
    GL.glEnable(GL.GL_MAP2_VERTEX_4)
    GL.glEnable(GL.GL_MAP2_COLOR_4)
    GL.glEnable(GL.GL_AUTO_NORMAL)
    GL.glMapGrid2f(3, math.nan, 1.0, 2, 0.0, math.inf)
    for mode in (GL.GL_POINT, GL.GL_LINE, GL.GL_FILL):
        GL.glEvalMesh2(mode, -1, 4, 0, 2)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glEvalPoint2(1, 1)
    GL.glEvalCoord2f(math.inf, -math.inf)
    GL.glEvalCoord2f(0.5, math.nan)
    GL.glEnd()
    assert np.isinf(GL.glGetMapfv(GL.GL_MAP2_COLOR_4, GL.GL_COEFF)).all()
    assert GL.glGetError() == GL.GL_NO_ERROR
