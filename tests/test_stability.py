"""Numerical stability (issue 6): the degenerate-case catalogue and adversarial inputs.

The contract: every input gives finite colors in [0, 1], at both precisions and through the
pipeline (feedback values finite), and raises no exception but the GL errors the specification
names. The named cases (``fixedgl.stability.catalogue``) are also held to the float64 equations
wherever those are defined, and to the value docs/stability.md states where they are not. The
lighting evaluation itself must not even warn: those calls run with warnings as errors.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from dataclasses import replace
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import fixedgl
import fixedgl.GL as gl
from fixedgl.stability.catalogue import (
    BASE_MATERIAL,
    CASES,
    DRIFT_CALLS,
    FACING_HEIGHTS,
    FULLY_LIT,
    GROUPS,
    LIGHT_OFF,
    NORMAL_FREE,
    W_VALUES,
    facing_case,
)
from fixedgl.stability.equations import clamped, equations, window_area
from fixedgl.stability.growth import NORMAL_LENGTHS, OFFSETS, scene_error, sweeps
from fixedgl.stability.measure import POINT, POLYGON, feedback_with_fixedgl, light_with_fixedgl, point_colors
from fixedgl.stability.scene import Scene, compose

PRECISIONS = ("float32", "float64")
POINT_CASES = [name for name, s in CASES.items() if s.primitive == "points"]
# float32 arithmetic on the lit terms (pow at exponent 128 dominates) against the float64 equations
FLOAT32_TOLERANCE = 1e-5
FLOAT64_TOLERANCE = 1e-9
WHITE = (1.0, 1.0, 1.0)


def without_warnings(function: Callable[[], Any]) -> Any:
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        return function()


def assert_contract(colors: np.ndarray | None, what: str = "") -> None:
    if colors is None:
        return
    assert np.all(np.isfinite(colors)), f"{what}: not finite: {colors}"
    assert np.all((colors >= 0) & (colors <= 1)), f"{what}: outside [0, 1]: {colors}"


def lit(s: Scene) -> dict[str, np.ndarray]:
    return without_warnings(lambda: light_with_fixedgl(s))


def rgb(s: Scene, label: str, precision: str = "float32") -> np.ndarray:
    return lit(s)[precision][s.labels.index(label), :3]


# --- the catalogue ----------------------------------------------------------------------------

def test_the_catalogue_has_every_group_of_the_issue() -> None:
    assert list(GROUPS) == ["normals", "singular modelviews", "light at the vertex", "attenuation",
                            "spot lights", "shininess", "far from the origin", "matrix drift", "w != 1",
                            "colors outside [0, 1]", "facing"]
    assert all(GROUPS.values())


@pytest.mark.parametrize("name", POINT_CASES)
def test_case_meets_the_contract(name: str) -> None:
    """Both precisions, and the pipeline: one finite point per vertex, the float32 colors."""
    s = CASES[name]
    colors = lit(s)
    for precision in PRECISIONS:
        assert_contract(colors[precision], f"{name} {precision}")
    records = feedback_with_fixedgl(s)
    assert [r.token for r in records] == [POINT] * len(s.vertices)
    for r in records:
        assert np.all(np.isfinite(r.window)) and np.all(np.isfinite(r.color))
    np.testing.assert_allclose(point_colors(records, len(s.vertices)), colors["float32"], atol=1e-7)


@pytest.mark.parametrize("name", POINT_CASES)
def test_case_follows_the_equations_where_they_are_defined(name: str) -> None:
    """Where the float64 equations give a value, fixedgl gives it (float64 to 1e-9, float32 to
    1e-5); float32 and float64 agree to 2e-5 everywhere, also where the equations give none."""
    s = CASES[name]
    colors = lit(s)
    reference = clamped(equations(s))
    defined = ~np.isnan(reference).any(axis=1)
    for precision, tolerance in (("float64", FLOAT64_TOLERANCE), ("float32", FLOAT32_TOLERANCE)):
        error = np.abs(colors[precision] - reference)[defined]
        worst = dict(zip(np.array(s.labels)[defined], error.max(axis=1)))
        assert error.max(initial=0) <= tolerance, (precision, worst)
    assert np.abs(colors["float32"] - colors["float64"]).max() <= 2e-5


# --- what fixedgl returns where the equations give nothing -----------------------------------

@pytest.mark.parametrize("mode", ["plain", "GL_NORMALIZE", "GL_RESCALE_NORMAL"])
def test_normals_without_a_direction_leave_the_normal_free_terms(mode: str) -> None:
    """Zero, NaN and Inf normals (Inf becomes NaN in the normal transform) light nothing that
    depends on the normal: emission and ambient terms remain, as in Mesa."""
    s = CASES[f"normals, {mode}"]
    for label in ("zero", "NaN", "+Inf", "Inf, Inf"):
        for precision in PRECISIONS:
            np.testing.assert_allclose(rgb(s, label, precision), NORMAL_FREE, atol=1e-7, err_msg=label)


def test_normalize_recovers_denormal_tiny_and_huge_normals() -> None:
    s = CASES["normals, GL_NORMALIZE"]
    for label in ("denormal 1e-40", "tiny 1e-20", "huge 1e30", "float32 max 3e38"):
        np.testing.assert_allclose(rgb(s, label), FULLY_LIT, atol=1e-6, err_msg=label)


def test_unnormalized_normals_scale_the_terms() -> None:
    """Without GL_NORMALIZE a tiny normal lights (almost) nothing and a huge one saturates."""
    for mode in ("plain", "GL_RESCALE_NORMAL"):
        s = CASES[f"normals, {mode}"]
        np.testing.assert_allclose(rgb(s, "tiny 1e-20"), NORMAL_FREE, atol=1e-7)
        np.testing.assert_allclose(rgb(s, "huge 1e30"), WHITE)


@pytest.mark.parametrize("name", ["glScalef(0, 1, 1)", "glScalef(0, 0, 0)", "rank 2 (row 3 = row 1 + row 2)"])
def test_singular_modelview_passes_normals_through(name: str) -> None:
    """No inverse: the normals are used untransformed (Mesa's fallback)."""
    s = CASES[f"modelview {name}"]
    untransformed = replace(s, draw_ops=())
    np.testing.assert_allclose(lit(s)["float32"], lit(untransformed)["float32"])


def test_a_light_on_the_vertex() -> None:
    """VP is the zero vector (no diffuse, no specular); the attenuation is 1/k0, or capped and
    saturating when k0 = 0. 1e-7 away, the light is an ordinary one."""
    for label, at_light in (("constant (1, 0, 0)", NORMAL_FREE), ("(1, 0, 1)", NORMAL_FREE),
                            ("linear only (0, 1, 0)", WHITE), ("quadratic only (0, 0, 1)", WHITE)):
        s = CASES[f"light at the vertex, attenuation {label}"]
        for precision in PRECISIONS:
            np.testing.assert_allclose(rgb(s, "at the light", precision), at_light, atol=1e-7, err_msg=label)


def test_a_vertex_on_the_eye_with_the_local_viewer() -> None:
    """VP_e is the zero vector there, so h = VP: the limit of approaching the eye from the front."""
    s = CASES["vertex at the eye, local viewer"]
    np.testing.assert_allclose(rgb(s, "at the eye"), rgb(s, "1e-7 in front"), atol=1e-6)


def test_extreme_attenuation() -> None:
    np.testing.assert_allclose(lit(CASES["attenuation (0, 0, 0)"])["float32"][:, :3], 1.0)
    for name in ("(1e30, 0, 0)", "(0, 1e30, 0)", "(0, 0, 1e30)", "(0, 0, 3e38)"):
        np.testing.assert_allclose(lit(CASES[f"attenuation {name}"])["float32"][:, :3],
                                   [LIGHT_OFF] * 2, atol=1e-7, err_msg=name)


def test_spot_cone_boundaries_are_inside() -> None:
    """GL 2.1: inside the cone where -VP . s >= cos(cutoff), the boundary included: cutoff 0 lights
    its axis, cutoff 90 lights a vertex level with the light (0^0 = 1 with exponent 0, 0^128 = 0)."""
    np.testing.assert_allclose(rgb(CASES["spot cutoff 0"], "on the axis"), FULLY_LIT, atol=1e-6)
    np.testing.assert_allclose(rgb(CASES["spot cutoff 0"], "1e-5 deg off"), LIGHT_OFF, atol=1e-7)
    exponent_0 = CASES["spot cutoff 90, exponent 0"]
    np.testing.assert_allclose(rgb(exponent_0, "90 deg"), rgb(exponent_0, "89.999 deg"), atol=1e-4)
    assert rgb(exponent_0, "90 deg")[1] > 0.5
    np.testing.assert_allclose(rgb(exponent_0, "90.001 deg"), LIGHT_OFF, atol=1e-7)
    np.testing.assert_allclose(rgb(CASES["spot cutoff 90, exponent 128"], "90 deg"), LIGHT_OFF, atol=1e-7)


def test_shininess_zero_is_one_where_n_dot_h_is_zero() -> None:
    """0^0 = 1: the full specular term wherever N.L > 0, even where N.H = 0."""
    s = CASES["shininess 0"]
    diffuse, specular = np.array(BASE_MATERIAL.diffuse[:3]), np.array(BASE_MATERIAL.specular[:3])
    for precision in PRECISIONS:
        colors = lit(s)[precision][:, :3]
        np.testing.assert_allclose(colors[0], NORMAL_FREE + diffuse / math.sqrt(2) + specular, atol=1e-6)
        np.testing.assert_allclose(colors[1], NORMAL_FREE + diffuse + specular, atol=1e-6)
        np.testing.assert_allclose(colors[2], NORMAL_FREE, atol=1e-7)


def test_shininess_128_just_below_one() -> None:
    s = CASES["shininess 128, N.H near 1"]
    reference = clamped(equations(s))
    for precision in PRECISIONS:
        assert np.abs(lit(s)[precision] - reference).max() <= FLOAT32_TOLERANCE / 4


@pytest.mark.parametrize("camera", ["near", "at the origin"])
def test_far_world_keeps_its_accuracy(camera: str) -> None:
    """Within 1e-5 of the float64 equations at world offsets up to 1e7, both precisions (Mesa's
    float32 pipeline is off by 1e-2 at 1e6 here: compat_tests/test_stability_mesa.py)."""
    sweep = next(s for s in sweeps() if s.name == "world offset")
    points = sweep.series[f"camera {camera}"]
    assert [x for x, _ in points] == list(OFFSETS) and OFFSETS[-1] == 1e7
    for offset, s in points:
        colors = lit(s)
        for precision in PRECISIONS:
            assert scene_error(s, colors[precision]) <= FLOAT32_TOLERANCE, (offset, precision)
        assert scene_error(s, colors["float64"]) <= 1e-12


def test_drift_after_1e5_rotations() -> None:
    """1e5 float64 glRotatef calls stay orthonormal to 1e-10 (6e-12 here) and light as the one exact
    rotation."""
    s = CASES["drift after 1e5 glRotatef"]
    (_, count, (_, angle, x, y, z)), = s.draw_ops
    assert count == DRIFT_CALLS
    gl.glMatrixMode(gl.GL_MODELVIEW)
    for _ in range(count):
        gl.glRotatef(angle, x, y, z)
    m = np.asarray(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)).reshape(4, 4).T
    np.testing.assert_allclose(m[:3, :3] @ m[:3, :3].T, np.eye(3), atol=1e-10)
    np.testing.assert_allclose(m, compose(s.draw_ops), atol=1e-10)
    assert scene_error(s, lit(s)["float64"]) <= 1e-10


def test_vertex_w_does_not_change_the_point() -> None:
    """(x, y, z, w) is the point (x/w, y/w, z/w) whatever w (also tiny or negative); w = 0 is the
    point at infinity, which sees the positional light along the reverse of its direction."""
    s = CASES["vertex w"]
    colors = lit(s)["float32"]
    for label in W_VALUES:
        if label != "w = 0":
            np.testing.assert_allclose(colors[s.labels.index(label)], colors[0], atol=1e-6, err_msg=label)
    far = replace(s, vertices=((0.5e12, 0.25e12, -1e12),), normals=(s.normals[0],), colors=(),
                  labels=("far",))
    np.testing.assert_allclose(colors[s.labels.index("w = 0")], lit(far)["float32"][0], atol=1e-6)


def test_light_w_does_not_change_the_light() -> None:
    """A light at (1, 0, 2) written with any w != 0 is the same light; w = 0 is the directional
    light along (1, 0, 2), where attenuation does not apply."""
    for attenuation in ((1.0, 0.0, 0.0), (1.0, 0.5, 0.0)):
        colors = {label: lit(CASES[f"light {label}, attenuation {attenuation}"])["float32"]
                  for label in W_VALUES}
        for label in W_VALUES:
            if label != "w = 0":
                np.testing.assert_allclose(colors[label], colors["w = 1"], atol=1e-6, err_msg=label)
    directional = [lit(CASES[f"light w = 0, attenuation {a}"])["float32"]
                   for a in ((1.0, 0.0, 0.0), (1.0, 0.5, 0.0))]
    np.testing.assert_array_equal(*directional)


def test_colors_outside_the_unit_range_are_clamped_at_the_end() -> None:
    """Out-of-range colors enter the equation as they are; only the results are clamped (the
    diffuse alpha 1.5 gives alpha 1, the vertex alpha -1 gives 0)."""
    material = lit(CASES["material outside [0, 1]"])["float32"]
    np.testing.assert_allclose(material[:, 3], 1.0)
    np.testing.assert_allclose(material[1, :3], [0.175, 0.0, 0.4125], atol=1e-6)
    vertex_colors = lit(CASES["vertex colors outside [0, 1]"])["float32"]
    np.testing.assert_allclose(vertex_colors[:, 3], 0.0)


def test_nan_and_inf_colors_give_zero_in_their_channel() -> None:
    """A NaN material channel is undefined: that channel is 0 (NaN clamps to 0); Inf times a
    zero factor (the vertex facing away) likewise; the other channels keep their values."""
    s = CASES["NaN and Inf in the material"]
    for precision in PRECISIONS:
        colors = lit(s)[precision]
        np.testing.assert_allclose(colors[:, 0], 0.0)
        np.testing.assert_allclose(colors[:, 1], [1.0, 0.0])
        np.testing.assert_allclose(colors[:, 2], clamped(equations(s))[:, 2], atol=1e-6)


@pytest.mark.parametrize("rotated", [False, True])
def test_sliver_facing_follows_the_exact_area(rotated: bool) -> None:
    """Through glBegin/glEnd and feedback: slivers take the front (red) or back (blue) color by
    the sign of their float64 window area, down to heights of 1e-8 (Mesa's float32 window
    coordinates call |e| <= 3e-8 zero-area, and front); zero area takes the front color."""
    s = facing_case(rotated)
    records = feedback_with_fixedgl(s)
    assert [r.token for r in records] == [POLYGON] * len(FACING_HEIGHTS)
    area = window_area(s)
    for e, a, r in zip(FACING_HEIGHTS, area, records):
        assert np.all(np.isfinite(r.window)) and np.all(np.isfinite(r.color))
        assert (a > 0) == (e > 0) and (a < 0) == (e < 0)
        expected = (0.0, 0.0, 1.0) if e < 0 else (1.0, 0.0, 0.0)
        np.testing.assert_array_equal(r.color[:, :3], [expected] * 3, err_msg=f"e = {e}")


def test_normal_length_does_not_matter_with_normalize_or_rescale() -> None:
    sweep = next(s for s in sweeps() if s.name == "normal length")
    for series, points in sweep.series.items():
        assert [x for x, _ in points] == list(NORMAL_LENGTHS)
        for length, s in points:
            for precision in PRECISIONS:
                error = scene_error(s, lit(s)[precision])
                assert error <= FLOAT32_TOLERANCE / 10, (series, length, precision)


def test_exponents_stay_accurate_to_128() -> None:
    sweep = next(s for s in sweeps() if s.name == "exponent")
    for series, points in sweep.series.items():
        for exponent, s in points:
            assert scene_error(s, lit(s)["float32"]) <= FLOAT32_TOLERANCE, (series, exponent)


def test_stability_command(capsys: pytest.CaptureFixture[str]) -> None:
    from fixedgl.cli import main

    assert main(["stability"]) == 0
    out = capsys.readouterr().out
    assert "### Error against world offset" in out and "all finite and in [0, 1]" in out


# --- adversarial inputs (hypothesis) ----------------------------------------------------------

SPECIAL = [0.0, -0.0, 1e-45, -1e-45, 1e-40, 1e-38, 1e-20, 1e-7, 1.0, -1.0, 1e7, 1e20, 1e30, 3.4e38, -3.4e38,
           1e300, -1e300, 5e-324, math.nan, math.inf, -math.inf]
adversarial = st.one_of(st.sampled_from(SPECIAL), st.floats(allow_nan=True, allow_infinity=True),
                        st.floats(-10, 10))
finite = st.one_of(st.sampled_from([0.0, 1e-30, -1e-7, 1.0, 1e7, -1e7]), st.floats(-1e7, 1e7))
vec3 = st.tuples(adversarial, adversarial, adversarial)
vec4 = st.tuples(adversarial, adversarial, adversarial, adversarial)
SETTINGS = settings(max_examples=150, deadline=None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture])
INVALID_VALUE = int(gl.GL_INVALID_VALUE)


def call_gl(function: Callable[..., Any], *args: Any, invalid_if: bool = False) -> None:
    """Call a GL entry point: it may fail only with the GL_INVALID_VALUE the specification names
    for its arguments (``invalid_if``), and must fail with it then."""
    try:
        function(*args)
    except fixedgl.GLError as error:
        assert invalid_if and error.err == INVALID_VALUE, (function, args, error)
    else:
        assert not invalid_if, (function, args)


def _stored(value: float) -> float:
    """A parameter as GL stores it (float32), the value its range is checked on."""
    with np.errstate(over="ignore"):
        return float(np.float32(value))


def light_everything(vertices: Any, normals: Any, colors: Any = None) -> None:
    """fixedgl.light at both precisions meets the contract, without warnings."""
    for precision in PRECISIONS:
        result = without_warnings(lambda p=precision: fixedgl.light(vertices, normals, colors, precision=p))
        for name in ("primary", "secondary", "back_primary", "back_secondary"):
            assert_contract(getattr(result, name), f"{precision} {name}")


def base_state(two_side: bool = True, local_viewer: bool = True) -> None:
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (0.5, 1.0, 2.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.5, 0.5, 0.5, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 60.0)
    gl.glLightf(gl.GL_LIGHT1, gl.GL_QUADRATIC_ATTENUATION, 0.25)
    for pname, value in ((gl.GL_SPECULAR, BASE_MATERIAL.specular), (gl.GL_EMISSION, BASE_MATERIAL.emission)):
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, pname, value)
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 32.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, int(two_side))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, int(local_viewer))


# In front of the eye, beside it, on it, and at infinity (w = 0).
VERTICES = np.array([[0.0, 0.0, -2.0, 1.0], [0.5, -0.25, -1.0, 1.0], [0.0, 0.0, 0.0, 1.0],
                     [1.0, 2.0, -3.0, 0.0]])


@SETTINGS
@given(normal=vec3, normalize=st.booleans(), rescale=st.booleans(), scale=adversarial, two_side=st.booleans())
def test_any_normal(ctx: Any, normal: tuple, normalize: bool, rescale: bool, scale: float,
                    two_side: bool) -> None:
    fixedgl.make_current(fixedgl.Context())
    base_state(two_side)
    (gl.glEnable if normalize else gl.glDisable)(gl.GL_NORMALIZE)
    (gl.glEnable if rescale else gl.glDisable)(gl.GL_RESCALE_NORMAL)
    call_gl(gl.glScalef, scale, scale, 1.0)
    light_everything(VERTICES, np.broadcast_to(normal, (len(VERTICES), 3)))


@SETTINGS
@given(index=st.integers(0, 1), position=vec4, direction=vec3, exponent=adversarial, cutoff=adversarial,
       attenuation=st.tuples(adversarial, adversarial, adversarial), color=vec4)
def test_any_light(ctx: Any, index: int, position: tuple, direction: tuple, exponent: float, cutoff: float,
                   attenuation: tuple, color: tuple) -> None:
    """Every light parameter; the only errors are GL_INVALID_VALUE for an exponent outside
    [0, 128], a cutoff outside [0, 90] and not 180, a negative attenuation (NaN passes, as in Mesa)."""
    fixedgl.make_current(fixedgl.Context())
    base_state()
    light = gl.GL_LIGHT0 + index
    call_gl(gl.glLightfv, light, gl.GL_POSITION, position)
    call_gl(gl.glLightfv, light, gl.GL_SPOT_DIRECTION, direction)
    call_gl(gl.glLightfv, light, gl.GL_AMBIENT, color)
    call_gl(gl.glLightfv, light, gl.GL_SPECULAR, color)
    e, c = _stored(exponent), _stored(cutoff)
    call_gl(gl.glLightf, light, gl.GL_SPOT_EXPONENT, exponent, invalid_if=e < 0 or e > 128)
    call_gl(gl.glLightf, light, gl.GL_SPOT_CUTOFF, cutoff, invalid_if=(c < 0 or c > 90) and c != 180)
    for pname, k in zip((gl.GL_CONSTANT_ATTENUATION, gl.GL_LINEAR_ATTENUATION, gl.GL_QUADRATIC_ATTENUATION),
                        attenuation):
        call_gl(gl.glLightf, light, pname, k, invalid_if=_stored(k) < 0)
    normals = np.array([[0.0, 0.0, 1.0], [0.6, 0.0, 0.8], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]])
    light_everything(VERTICES, normals)


@SETTINGS
@given(ambient=vec4, diffuse=vec4, specular=vec4, emission=vec4, shininess=adversarial, vertex_color=vec4,
       mode=st.sampled_from([None, gl.GL_AMBIENT_AND_DIFFUSE, gl.GL_SPECULAR, gl.GL_EMISSION]),
       separate=st.booleans())
def test_any_material_and_color(ctx: Any, ambient: tuple, diffuse: tuple, specular: tuple,
                                emission: tuple, shininess: float, vertex_color: tuple, mode: int | None,
                                separate: bool) -> None:
    fixedgl.make_current(fixedgl.Context())
    base_state()
    for pname, value in ((gl.GL_AMBIENT, ambient), (gl.GL_DIFFUSE, diffuse), (gl.GL_SPECULAR, specular),
                         (gl.GL_EMISSION, emission)):
        call_gl(gl.glMaterialfv, gl.GL_FRONT_AND_BACK, pname, value)
    s = _stored(shininess)
    call_gl(gl.glMaterialf, gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, shininess, invalid_if=s < 0 or s > 128)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL,
                     gl.GL_SEPARATE_SPECULAR_COLOR if separate else gl.GL_SINGLE_COLOR)
    if mode is not None:
        gl.glColorMaterial(gl.GL_FRONT_AND_BACK, mode)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
    normals = np.array([[0.0, 0.0, 1.0], [0.6, 0.0, 0.8], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]])
    light_everything(VERTICES, normals, np.broadcast_to(vertex_color, (len(VERTICES), 4)))


@SETTINGS
@given(matrix=st.lists(adversarial, min_size=16, max_size=16), rotation=vec4, translation=vec3,
       vertex=vec4, normalize=st.booleans())
def test_any_modelview_and_vertex(ctx: Any, matrix: list, rotation: tuple, translation: tuple, vertex: tuple,
                                  normalize: bool) -> None:
    """Arbitrary matrices (singular, NaN, huge) and vertex coordinates (NaN, Inf, w = 0)."""
    fixedgl.make_current(fixedgl.Context())
    base_state()
    (gl.glEnable if normalize else gl.glDisable)(gl.GL_NORMALIZE)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    call_gl(gl.glLoadMatrixd, matrix)
    call_gl(gl.glRotated, *rotation)
    call_gl(gl.glTranslated, *translation)
    vertices = np.vstack([VERTICES, vertex])
    normals = np.array([[0.0, 0.0, 1.0], [0.6, 0.0, 0.8], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0], [0.3, 0.3, 0.9]])
    light_everything(vertices, normals)


@st.composite
def pipeline_vertex(draw: Any) -> tuple[float, float, float, float]:
    """Finite coordinates up to 1e7 and any w, including 0, tiny, negative and huge: clipping
    through the eye, (0, 0, 0, 0) vertices and w cancelling to 0 must never reach the output."""
    w = draw(st.one_of(st.sampled_from([1.0, 2.0, 1e-3, 1e3, 0.0, -1.0, 1e-30, -1e-30, 1e30]),
                       st.floats(-1e3, 1e3)))
    return (draw(finite), draw(finite), draw(finite), w)


@SETTINGS
@given(vertices=st.lists(pipeline_vertex(), min_size=3, max_size=9),
       normals=st.lists(vec3, min_size=9, max_size=9),
       mode=st.sampled_from([gl.GL_POINTS, gl.GL_TRIANGLES, gl.GL_TRIANGLE_STRIP, gl.GL_LINES]),
       normalize=st.booleans(), extent=st.sampled_from([1.0, 1e3, 1e7]))
def test_any_vertices_through_the_pipeline(ctx: Any, vertices: list, normals: list, mode: int,
                                           normalize: bool, extent: float) -> None:
    """glBegin/glEnd in feedback: every value GL writes is finite, every color in [0, 1]."""
    fixedgl.make_current(fixedgl.Context())
    base_state()
    (gl.glEnable if normalize else gl.glDisable)(gl.GL_NORMALIZE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-extent, extent, -extent, extent, -extent, extent)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glRotatef(30.0, 1.0, 1.0, 0.0)
    gl.glViewport(0, 0, 100, 100)
    buffer = gl.glFeedbackBuffer(4096, gl.GL_3D_COLOR)
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glBegin(mode)
    for v, n in zip(vertices, normals):
        gl.glNormal3f(*n)
        gl.glVertex4f(*v)
    gl.glEnd()
    records = gl.glRenderMode(gl.GL_RENDER)
    size = sum(1 + (int(r[0]) == POLYGON) + (len(r) - 1) * 7 for r in records)
    assert np.all(np.isfinite(buffer[:size]))
    for record in records:
        for v in record[1:]:
            assert_contract(np.asarray(v.color), "feedback color")
