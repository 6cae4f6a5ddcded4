"""Each term of the lighting equation against values computed by hand, in both precisions."""

from __future__ import annotations

import math

import numpy as np
import pytest

import fixedgl
import fixedgl.GL as gl
from tests.conftest import lecture_scene, unit

PRECISIONS = pytest.mark.parametrize("precision", ["float32", "float64"])
TOL = 2e-6


def only_light0(ambient=(0, 0, 0, 1), diffuse=(0, 0, 0, 1), specular=(0, 0, 0, 1)):
    """LIGHT0 alone, no scene ambient, black material: each test switches on the term it checks."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    for pname, value in ((gl.GL_AMBIENT, ambient), (gl.GL_DIFFUSE, diffuse), (gl.GL_SPECULAR, specular)):
        gl.glLightfv(gl.GL_LIGHT0, pname, value)
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, pname, (0, 0, 0, 1))


@PRECISIONS
def test_emission_and_scene_ambient(precision):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.1, 0.2, 0.3, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.5, 0.5, 1.0, 1))
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.2, 0.4, 0.1, 1))
    lit = fixedgl.light([[0, 0, 0]], [[0, 0, 1]], precision=precision)
    np.testing.assert_allclose(lit.primary[0], (0.2, 0.4, 0.4, 1.0), atol=TOL)


@PRECISIONS
def test_light_ambient_is_not_gated_by_the_normal(precision):
    only_light0(ambient=(0.5, 0.5, 0.5, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.4, 0.2, 1.0, 1))
    lit = fixedgl.light([[0, 0, 0]], [[0, 0, -1]], precision=precision)  # facing away
    np.testing.assert_allclose(lit.primary[0, :3], (0.2, 0.1, 0.5), atol=TOL)


@PRECISIONS
def test_diffuse_is_lambert_cosine(precision):
    only_light0(diffuse=(1, 1, 1, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.5, 1.0, 0.25, 0.7))
    angle = math.radians(60)
    normals = [[0, math.sin(angle), math.cos(angle)], [0, 0, -1]]
    lit = fixedgl.light([[0, 0, 0], [0, 0, 0]], normals, precision=precision)
    np.testing.assert_allclose(lit.primary[0], (0.25, 0.5, 0.125, 0.7), atol=TOL)
    np.testing.assert_allclose(lit.primary[1], (0, 0, 0, 0.7), atol=TOL)


@PRECISIONS
def test_specular_blinn_half_vector_infinite_viewer(precision):
    only_light0(specular=(1, 1, 1, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 1, 1, 0))  # 45 degrees up
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1, 0.5, 0.25, 1))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 10)
    n = unit([0, 0.2, 1])
    h = unit(unit([0, 1, 1]) + [0, 0, 1])
    expected = float(n @ h) ** 10
    lit = fixedgl.light([[3, -2, -5]], [n], precision=precision)
    np.testing.assert_allclose(lit.primary[0, :3], expected * np.array([1, 0.5, 0.25]), atol=TOL)


@PRECISIONS
def test_specular_local_viewer_uses_the_eye_direction(precision):
    only_light0(specular=(1, 1, 1, 1))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 0, 1))  # at the eye
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 20)
    vertex = np.array([1.0, 0.0, -1.0])
    n = unit([0.3, 0.1, 1.0])
    to_light = unit(-vertex)
    h = unit(to_light + unit(-vertex))
    expected = float(n @ h) ** 20
    lit = fixedgl.light([vertex], [n], precision=precision)
    np.testing.assert_allclose(lit.primary[0, :3], expected, atol=TOL)


@PRECISIONS
def test_specular_is_gated_on_n_dot_l_not_n_dot_h(precision):
    only_light0(specular=(1, 1, 1, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 1, -0.2, 0))  # grazing from behind
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 1)
    n = unit([0, -0.3, 1])  # n.L < 0 but n.H > 0
    assert n @ unit([0, 1, -0.2]) < 0 and n @ unit(unit([0, 1, -0.2]) + [0, 0, 1]) > 0
    lit = fixedgl.light([[0, 0, 0]], [n], precision=precision)
    np.testing.assert_allclose(lit.primary[0, :3], 0, atol=TOL)


@PRECISIONS
def test_shininess_zero_gives_full_specular_where_lit(precision):
    only_light0(specular=(0.5, 0.5, 0.5, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1, 1, 1, 1))
    lit = fixedgl.light([[0, 0, 0], [0, 0, 0]], [unit([1, 0, 0.01]), [0, 0, -1]], precision=precision)
    np.testing.assert_allclose(lit.primary[:, :3], [[0.5] * 3, [0] * 3], atol=TOL)


@PRECISIONS
def test_attenuation(precision):
    only_light0(diffuse=(1, 1, 1, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 2, 1))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_CONSTANT_ATTENUATION, 0.5)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.25)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, 0.125)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1, 1, 1, 1))
    d = 4.0  # vertex at z = -2
    expected = 1 / (0.5 + 0.25 * d + 0.125 * d * d)
    lit = fixedgl.light([[0, 0, -2]], [[0, 0, 1]], precision=precision)
    np.testing.assert_allclose(lit.primary[0, :3], expected, atol=TOL)


@PRECISIONS
def test_attenuation_does_not_apply_to_directional_lights(precision):
    only_light0(diffuse=(1, 1, 1, 1))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_CONSTANT_ATTENUATION, 4)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1, 1, 1, 1))
    lit = fixedgl.light([[0, 0, -9]], [[0, 0, 1]], precision=precision)
    np.testing.assert_allclose(lit.primary[0, :3], 1, atol=TOL)


@PRECISIONS
def test_spot_exponent_and_cone(precision):
    only_light0(diffuse=(1, 1, 1, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 0, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0, 0, -2))  # need not be unit length
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 30)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 4)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1, 1, 1, 1))
    inside = np.array([math.tan(math.radians(20)), 0, -1])
    outside = np.array([math.tan(math.radians(35)), 0, -1])
    normal_in, normal_out = unit(-inside), unit(-outside)  # facing the light: n.L = 1
    lit = fixedgl.light([inside, outside], [normal_in, normal_out], precision=precision)
    np.testing.assert_allclose(lit.primary[0, :3], math.cos(math.radians(20)) ** 4, atol=TOL)
    np.testing.assert_allclose(lit.primary[1, :3], 0, atol=TOL)


@PRECISIONS
def test_spot_applies_to_directional_lights_too(precision):
    only_light0(diffuse=(1, 1, 1, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, unit([0, 1, -1]))  # 45 degrees off -VP
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 2)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1, 1, 1, 1))
    lit = fixedgl.light([[0, 0, 0]], [[0, 0, 1]], precision=precision)
    np.testing.assert_allclose(lit.primary[0, :3], 1, atol=TOL)  # cutoff 180: no spot at all
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 60)
    lit = fixedgl.light([[0, 0, 0]], [[0, 0, 1]], precision=precision)
    np.testing.assert_allclose(lit.primary[0, :3], 0.5, atol=TOL)  # cos(45)^2
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 40)
    np.testing.assert_allclose(fixedgl.light([[0, 0, 0]], [[0, 0, 1]], precision=precision).primary[0, :3], 0)


@PRECISIONS
def test_two_sided_uses_back_material_and_reversed_normal(precision):
    only_light0(diffuse=(1, 1, 1, 1))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1, 0, 0, 1))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0, 0, 1, 0.5))
    lit = fixedgl.light([[0, 0, 0]], [[0, 0, -1]], precision=precision)  # back faces the light
    np.testing.assert_allclose(lit.primary[0], (0, 0, 0, 1), atol=TOL)
    np.testing.assert_allclose(lit.back_primary[0], (0, 0, 1, 0.5), atol=TOL)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 0)
    assert fixedgl.light([[0, 0, 0]], [[0, 0, -1]], precision=precision).back_primary is None


@PRECISIONS
def test_separate_specular_moves_specular_to_secondary(precision):
    only_light0(diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.5, 0, 0, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0, 0.25, 0, 1))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    lit = fixedgl.light([[0, 0, 0]], [[0, 0, 1]], precision=precision)
    np.testing.assert_allclose(lit.primary[0], (0.5, 0, 0, 1), atol=TOL)
    np.testing.assert_allclose(lit.secondary[0], (0, 0.25, 0, 1), atol=TOL)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SINGLE_COLOR)
    lit = fixedgl.light([[0, 0, 0]], [[0, 0, 1]], precision=precision)
    np.testing.assert_allclose(lit.primary[0], (0.5, 0.25, 0, 1), atol=TOL)
    np.testing.assert_allclose(lit.secondary[0], (0, 0, 0, 1), atol=TOL)


@PRECISIONS
def test_results_are_clamped(precision):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (2, -1, 0.5, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0, 0, 0, 3))
    lit = fixedgl.light([[0, 0, 0]], [[0, 0, 1]], precision=precision)
    # e + a_cm * a_cs = (2.04, -0.96, 0.54), alpha 3: each clamped to [0, 1]
    np.testing.assert_allclose(lit.primary[0], (1, 0, 0.54, 1), atol=TOL)


@PRECISIONS
def test_disabled_light_and_disabled_lighting(precision):
    lecture_scene()
    gl.glDisable(gl.GL_LIGHT0)
    lit = fixedgl.light([[0, 0, 0]], [[0, -1, 0]], precision=precision)
    np.testing.assert_allclose(lit.primary[0], (0.2, 0, 0, 1), atol=TOL)  # scene ambient only
    gl.glDisable(gl.GL_LIGHTING)
    lit = fixedgl.light([[0, 0, 0]], [[0, -1, 0]], colors=[[0.3, 1.5, -1]], precision=precision)
    np.testing.assert_allclose(lit.primary[0], (0.3, 1, 0, 1), atol=TOL)


@pytest.mark.parametrize("mode, terms", [
    (gl.GL_AMBIENT, ("ambient",)), (gl.GL_DIFFUSE, ("diffuse",)), (gl.GL_SPECULAR, ("specular",)),
    (gl.GL_EMISSION, ("emission",)), (gl.GL_AMBIENT_AND_DIFFUSE, ("ambient", "diffuse")),
])
@pytest.mark.parametrize("face", [gl.GL_FRONT, gl.GL_BACK, gl.GL_FRONT_AND_BACK])
@PRECISIONS
def test_color_material_arrays_match_explicit_materials(precision, face, mode, terms):
    """Per-vertex colors through GL_COLOR_MATERIAL equal setting the material per vertex."""
    lecture_scene()
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glMaterialfv(gl.GL_BACK, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1))
    rng = np.random.default_rng(7)
    vertices = rng.uniform(-2, 2, (6, 3))
    normals = rng.normal(size=(6, 3))
    gl.glEnable(gl.GL_NORMALIZE)
    colors = rng.uniform(0, 1, (6, 4))
    gl.glColorMaterial(face, mode)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    tracked = fixedgl.light(vertices, normals, colors, precision=precision)
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    pname = {"ambient": gl.GL_AMBIENT, "diffuse": gl.GL_DIFFUSE, "specular": gl.GL_SPECULAR,
             "emission": gl.GL_EMISSION}
    for i in range(6):
        for term in terms:
            gl.glMaterialfv(face, pname[term], colors[i])
        explicit = fixedgl.light(vertices[i:i + 1], normals[i:i + 1], precision=precision)
        np.testing.assert_allclose(tracked.primary[i], explicit.primary[0], atol=TOL)
        np.testing.assert_allclose(tracked.back_primary[i], explicit.back_primary[0], atol=TOL)


def test_color_material_tracks_current_color_in_state():
    gl.glColor4f(0.1, 0.2, 0.3, 0.4)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)  # copies the current color at once
    np.testing.assert_allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE), (0.1, 0.2, 0.3, 0.4))
    np.testing.assert_allclose(gl.glGetMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE), (0.8, 0.8, 0.8, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1, 1, 1, 1))  # tracked: ignored
    np.testing.assert_allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE), (0.1, 0.2, 0.3, 0.4))
    gl.glColor3f(0.5, 0.6, 0.7)
    np.testing.assert_allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE), (0.5, 0.6, 0.7, 1))
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_SPECULAR)  # while enabled: copies to the new term
    np.testing.assert_allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR), (0.5, 0.6, 0.7, 1))
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(0, 0, 0)  # no longer tracked: the material keeps the last value
    np.testing.assert_allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR), (0.5, 0.6, 0.7, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1, 1, 1, 1))
    np.testing.assert_allclose(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE), (1, 1, 1, 1))


# --- huge times tiny: a factor beyond any cap times one that vanishes ---------------------------
# Each state has one factor far beyond CONTRIBUTION_LIMIT (1e18), or beyond float32, and another
# below its reciprocal; their product, the literal equation's, is moderate or saturates. Every
# evaluator must give that product. Expected values are the equation evaluated here in float64.

EVALUATORS = pytest.mark.parametrize("evaluator", ["float64", "numpy", "fused"])


def light_with(evaluator: str, vertex, normal) -> fixedgl.Lit:
    """One vertex lit by ``evaluator``: the reference, the numpy plan (a float32 batch below the
    fused kernels' size) or the fused kernels (the vertex repeated into a batch they take)."""
    from fixedgl.lighting import fused
    from fixedgl.lighting.kernels import FUSED_MIN_VERTICES, use_kernels

    if evaluator == "float64":
        return fixedgl.light([vertex], [normal], precision="float64")
    if evaluator == "numpy":
        use_kernels("numpy")
        try:
            return fixedgl.light([vertex], [normal])
        finally:
            use_kernels("fused")
    pytest.importorskip("numba")
    calls = fused.KERNEL_STATS.calls
    lit = fixedgl.light(np.tile(vertex, (FUSED_MIN_VERTICES, 1)), np.tile(normal, (FUSED_MIN_VERTICES, 1)))
    assert fused.KERNEL_STATS.calls == calls + 1, "the fused kernels did not run"
    assert np.all(lit.primary == lit.primary[0])
    return lit


def directional_spot_specular(scale: float, shininess: float, exponent: float, cutoff: float,
                              spot_cosine: float) -> float:
    """LIGHT0 along +z (so h = +z), a spot at ``spot_cosine`` off its direction, specular only;
    the modelview scales by ``scale`` without GL_NORMALIZE, so the eye normal of (0, 0, 1) is
    (0, 0, 1/scale). Returns the literal ``spot * (n . h)^shininess``."""
    only_light0(specular=(1, 1, 1, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))
    sine = math.sqrt(1 - spot_cosine**2)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (sine, 0, -spot_cosine))  # -VP . s = spot_cosine
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, cutoff)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, exponent)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1, 0.5, 0.25, 1))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, shininess)
    gl.glScalef(scale, scale, scale)
    return spot_cosine**exponent * (1 / scale) ** shininess


@EVALUATORS
def test_a_huge_power_times_a_tiny_spot_factor_saturates(evaluator):
    """The state an independent check found: (n . h)^96 ~ 1e32 (eye normal of length 2.2) times a
    spot factor ~1e-18 is ~1e14: the specular color saturates, as in Mesa."""
    product = directional_spot_specular(0.45, 96, 44.6, 79.7, 0.39)
    assert 1e13 < product and (1 / 0.45) ** 96 > 1e18
    lit = light_with(evaluator, [0, 0, 0], [0, 0, 1])
    np.testing.assert_allclose(lit.primary[0, :3], (1, 1, 1), atol=TOL)


@EVALUATORS
@pytest.mark.parametrize("scale, shininess, exponent, cutoff", [
    (0.45, 96, 128, 79.7),  # the power ~1e33, beyond the cap, within float32
    (0.05, 128, 128, 90),  # the power ~1e166 and the spot ~1e-167: both beyond float32
])
def test_a_huge_power_times_a_tiny_spot_factor_is_their_product(evaluator, scale, shininess, exponent,
                                                                cutoff):
    target = 0.3  # choose the spot cosine for a product of 0.3
    cosine = 2 ** ((math.log2(target) - shininess * math.log2(1 / scale)) / exponent)
    product = directional_spot_specular(scale, shininess, exponent, cutoff, cosine)
    assert product == pytest.approx(target, rel=1e-9)
    lit = light_with(evaluator, [0, 0, 0], [0, 0, 1])
    np.testing.assert_allclose(lit.primary[0, :3], product * np.array([1, 0.5, 0.25]), atol=2e-5)


@EVALUATORS
@pytest.mark.parametrize("ambient", [False, True])
def test_a_huge_attenuation_times_a_tiny_spot_factor_is_their_product(evaluator, ambient):
    """att = 1e24 (constant attenuation 1e-24) times spot ~4e-25: diffuse (and ambient) 0.4."""
    only_light0(diffuse=(1, 1, 1, 1), ambient=(1, 1, 1, 1) if ambient else (0, 0, 0, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 1))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_CONSTANT_ATTENUATION, 1e-24)
    target, exponent = 0.4, 128
    cosine = 2 ** (math.log2(target * 1e-24) / exponent)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (math.sqrt(1 - cosine**2), 0, -cosine))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 80)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, exponent)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1, 0.5, 0.25, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.25, 0.25, 0.25, 1))
    product = 1e24 * cosine**exponent  # n . VP = 1: the light is straight above the vertex
    assert product == pytest.approx(target, rel=1e-6)
    lit = light_with(evaluator, [0, 0, 0], [0, 0, 1])
    expected = product * (np.array([1, 0.5, 0.25]) + (0.25 if ambient else 0.0))
    np.testing.assert_allclose(lit.primary[0, :3], expected, atol=2e-5)
