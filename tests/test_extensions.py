"""The opt-in illumination-model extensions (fixedgl.extensions, issue 8)."""

from __future__ import annotations

import math
from dataclasses import fields

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from test_properties import FAST_VS_REFERENCE, all_colors, apply, geometry, lighting_state

import fixedgl
import fixedgl.GL as gl
from fixedgl import constants
from fixedgl import extensions as ext
from fixedgl.lighting.key import LightingKey, LightKey

PRECISIONS = ("float32", "float64")
FALLOFFS = (gl.FIXEDGL_ATTENUATION_LINEAR, gl.FIXEDGL_ATTENUATION_QUADRATIC,
            gl.FIXEDGL_ATTENUATION_SMOOTH, gl.FIXEDGL_ATTENUATION_GAUSSIAN)
MODELS = (gl.FIXEDGL_ATTENUATION_GL, *FALLOFFS)


def expect_error(code, call, *args):
    with pytest.raises(fixedgl.GLError) as caught:
        call(*args)
    assert caught.value.err == code


# --- enums, defaults, queries, errors ------------------------------------------------------------

def test_enums_are_exported_and_collide_with_no_gl_constant():
    values = {getattr(ext, name) for name in ext.__all__ if name.startswith("FIXEDGL_")}
    assert len(values) == 10 and all(v >= ext.EXTENSION_ENUM_BASE for v in values)
    gl_values = {int(v) for k, v in vars(constants).items() if k.startswith("GL") and isinstance(v, int)}
    assert not values & gl_values
    for name in ext.__all__:
        assert getattr(gl, name) is getattr(ext, name)


def test_defaults_are_gl():
    assert gl.glGetIntegerv(gl.FIXEDGL_SPECULAR_MODEL) == gl.FIXEDGL_BLINN_PHONG
    assert gl.glGetFloatv(gl.FIXEDGL_SPECULAR_MODEL) == float(gl.FIXEDGL_BLINN_PHONG)
    for i in range(8):
        assert gl.glGetLightiv(gl.GL_LIGHT0 + i, gl.FIXEDGL_ATTENUATION_MODEL) == gl.FIXEDGL_ATTENUATION_GL
        assert gl.glGetLightfv(gl.GL_LIGHT0 + i, gl.FIXEDGL_ATTENUATION_RADIUS) == 1.0


def test_set_and_query():
    gl.glLightModeli(gl.FIXEDGL_SPECULAR_MODEL, gl.FIXEDGL_PHONG)
    assert gl.glGetIntegerv(gl.FIXEDGL_SPECULAR_MODEL) == gl.FIXEDGL_PHONG
    for model in MODELS:
        gl.glLighti(gl.GL_LIGHT3, gl.FIXEDGL_ATTENUATION_MODEL, model)
        assert gl.glGetLightiv(gl.GL_LIGHT3, gl.FIXEDGL_ATTENUATION_MODEL) == model
        assert gl.glGetLightfv(gl.GL_LIGHT3, gl.FIXEDGL_ATTENUATION_MODEL) == float(model)
    gl.glLightf(gl.GL_LIGHT3, gl.FIXEDGL_ATTENUATION_RADIUS, 2.5)
    assert gl.glGetLightfv(gl.GL_LIGHT3, gl.FIXEDGL_ATTENUATION_RADIUS) == 2.5
    assert gl.glGetLightiv(gl.GL_LIGHT3, gl.FIXEDGL_ATTENUATION_RADIUS) == 2
    gl.glLightfv(gl.GL_LIGHT3, gl.FIXEDGL_ATTENUATION_MODEL, [float(gl.FIXEDGL_ATTENUATION_SMOOTH)])
    assert gl.glGetLightiv(gl.GL_LIGHT3, gl.FIXEDGL_ATTENUATION_MODEL) == gl.FIXEDGL_ATTENUATION_SMOOTH
    assert gl.glGetLightiv(gl.GL_LIGHT0, gl.FIXEDGL_ATTENUATION_MODEL) == gl.FIXEDGL_ATTENUATION_GL


def test_errors_change_no_state(ctx):
    gl.glLightf(gl.GL_LIGHT1, gl.FIXEDGL_ATTENUATION_RADIUS, 3.0)
    gl.glLighti(gl.GL_LIGHT1, gl.FIXEDGL_ATTENUATION_MODEL, gl.FIXEDGL_ATTENUATION_LINEAR)
    before = ctx.lighting.lights, ctx.lighting.model
    for radius in (0.0, -1.0, -0.0, float("nan")):
        expect_error(gl.GL_INVALID_VALUE, gl.glLightf, gl.GL_LIGHT1, gl.FIXEDGL_ATTENUATION_RADIUS, radius)
    expect_error(gl.GL_INVALID_VALUE, gl.glLighti, gl.GL_LIGHT1, gl.FIXEDGL_ATTENUATION_RADIUS, 0)
    for bad in (0, 1, gl.GL_LINEAR, gl.FIXEDGL_PHONG, gl.FIXEDGL_ATTENUATION_RADIUS):
        expect_error(gl.GL_INVALID_ENUM, gl.glLighti, gl.GL_LIGHT1, gl.FIXEDGL_ATTENUATION_MODEL, bad)
    for bad in (0, gl.GL_SINGLE_COLOR, gl.FIXEDGL_ATTENUATION_GL):
        expect_error(gl.GL_INVALID_ENUM, gl.glLightModeli, gl.FIXEDGL_SPECULAR_MODEL, bad)
    expect_error(gl.GL_INVALID_ENUM, gl.glLighti, gl.GL_LIGHT0 + 8, gl.FIXEDGL_ATTENUATION_MODEL,
                 gl.FIXEDGL_ATTENUATION_LINEAR)
    assert (ctx.lighting.lights, ctx.lighting.model) == before


def test_push_attrib_saves_the_extensions():
    gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    gl.glLightModeli(gl.FIXEDGL_SPECULAR_MODEL, gl.FIXEDGL_PHONG)
    gl.glLighti(gl.GL_LIGHT0, gl.FIXEDGL_ATTENUATION_MODEL, gl.FIXEDGL_ATTENUATION_GAUSSIAN)
    gl.glLightf(gl.GL_LIGHT0, gl.FIXEDGL_ATTENUATION_RADIUS, 7.0)
    gl.glPopAttrib()
    assert gl.glGetIntegerv(gl.FIXEDGL_SPECULAR_MODEL) == gl.FIXEDGL_BLINN_PHONG
    assert gl.glGetLightiv(gl.GL_LIGHT0, gl.FIXEDGL_ATTENUATION_MODEL) == gl.FIXEDGL_ATTENUATION_GL
    assert gl.glGetLightfv(gl.GL_LIGHT0, gl.FIXEDGL_ATTENUATION_RADIUS) == 1.0


# --- hand-computed values ---------------------------------------------------------------------------

def specular_only(shininess):
    """Light 0 white specular only, a white specular material, nothing else."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0, 0, 0, 1))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT_AND_DIFFUSE, (0, 0, 0, 1))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (1, 1, 1, 1))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, shininess)


def red(vertices, normals, precision):
    return fixedgl.light(vertices, normals, precision=precision).primary[:, 0]


@pytest.mark.parametrize("precision", PRECISIONS)
def test_phong_infinite_viewer(precision):
    specular_only(20.0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 1, 1, 0))  # L = (0, 1, 1)/sqrt 2
    v = [(0, 0, 0), (3, -2, -5)]  # the infinite viewer: E = (0, 0, 1) for every vertex
    n = [(0, 0, 1), (0, 0, 1)]
    blinn = math.cos(math.radians(22.5)) ** 20  # h halves the 45 degrees between L and E
    assert red(v, n, precision) == pytest.approx([blinn] * 2, abs=2e-6)
    gl.glLightModeli(gl.FIXEDGL_SPECULAR_MODEL, gl.FIXEDGL_PHONG)
    # R = 2 (L.n) n - L = (0, -1, 1)/sqrt 2, R.E = 1/sqrt 2
    assert red(v, n, precision) == pytest.approx([2.0**-10] * 2, abs=2e-6)


@pytest.mark.parametrize("precision", PRECISIONS)
def test_phong_local_viewer(precision):
    specular_only(5.0)
    gl.glLightModeli(gl.FIXEDGL_SPECULAR_MODEL, gl.FIXEDGL_PHONG)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1, 1, 0, 1))
    # vertex (1, 0, -1): L = (0, 1, 1)/sqrt 2, R = (0, -1, 1)/sqrt 2, E = (-1, 0, 1)/sqrt 2, R.E = 1/2
    # vertex (1, -1, -2): L = (0, 2, 2)/|..| likewise, E = (-1, 1, 2)/sqrt 6, R.E = 1/sqrt 12
    v = [(1, 0, -1), (1, -1, -2)]
    n = [(0, 0, 1), (0, 0, 1)]
    assert red(v, n, precision) == pytest.approx([0.5**5, 12**-2.5], abs=2e-6)


@pytest.mark.parametrize("precision", PRECISIONS)
def test_phong_gating_and_zero_shininess(precision):
    specular_only(0.0)
    gl.glLightModeli(gl.FIXEDGL_SPECULAR_MODEL, gl.FIXEDGL_PHONG)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 1, 1, 0))
    # 0^0 = 1 in front of the light (f_i = 1), and nothing behind it (f_i = 0)
    assert list(red([(0, 0, 0)] * 2, [(0, 0, 1), (0, 0, -1)], precision)) == [1.0, 0.0]
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 10.0)
    # n = (0, -1, 0): n.L < 0 gates it off, although R = (0, -1, -1)/sqrt 2 ... R.E < 0 anyway;
    # n = (0, 1, 0): R = (0, 1, -1)/sqrt 2, R.E < 0, clamped to 0
    assert list(red([(0, 0, 0)] * 2, [(0, -1, 0), (0, 1, 0)], precision)) == [0.0, 0.0]


def diffuse_only_local_light(model, radius=2.0):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (0, 0, 0, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, (1, 1, 1, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 0, 1))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.5)  # ignored by the radius models
    gl.glLighti(gl.GL_LIGHT0, gl.FIXEDGL_ATTENUATION_MODEL, model)
    gl.glLightf(gl.GL_LIGHT0, gl.FIXEDGL_ATTENUATION_RADIUS, radius)


DISTANCES = (0.0, 0.5, 1.0, 2.0, 3.0)
EXPECTED = {
    gl.FIXEDGL_ATTENUATION_GL: [1 / (1 + 0.5 * d) for d in DISTANCES],
    gl.FIXEDGL_ATTENUATION_LINEAR: [1.0, 0.75, 0.5, 0.0, 0.0],
    gl.FIXEDGL_ATTENUATION_QUADRATIC: [1.0, 0.5625, 0.25, 0.0, 0.0],
    gl.FIXEDGL_ATTENUATION_SMOOTH: [1.0, (15 / 16) ** 2, 0.5625, 0.0, 0.0],
    gl.FIXEDGL_ATTENUATION_GAUSSIAN: [math.exp(-(d * d) / 4) for d in DISTANCES],
}


@pytest.mark.parametrize("precision", PRECISIONS)
@pytest.mark.parametrize("model", MODELS)
def test_falloffs(model, precision):
    diffuse_only_local_light(model)
    v = [(0, 0, -d) for d in DISTANCES]
    n = [(0, 0, 1)] * len(v)  # faces the light: n . VP = 1 (the light on the vertex: VP = 0, no diffuse)
    got = red(v, n, precision)
    assert got[0] == 0.0  # at d = 0 only ambient (black) is left
    assert got[1:] == pytest.approx(EXPECTED[model][1:], abs=2e-6)
    # the factor also weighs the light's ambient term, so d = 0 shows the factor there: 1
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (1, 1, 1, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0, 0, 0, 1))
    assert red(v, n, precision) == pytest.approx(EXPECTED[model], abs=2e-6)


@pytest.mark.parametrize("precision", PRECISIONS)
@pytest.mark.parametrize("model", FALLOFFS)
def test_directional_lights_are_not_attenuated(model, precision):
    diffuse_only_local_light(model, radius=0.01)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))
    assert list(red([(0, 0, -100), (5, 5, 5)], [(0, 0, 1)] * 2, precision)) == [1.0, 1.0]


def test_radius_scales_the_falloff():
    diffuse_only_local_light(gl.FIXEDGL_ATTENUATION_LINEAR, radius=10.0)
    assert red([(0, 0, -4)], [(0, 0, 1)], "float64")[0] == pytest.approx(0.6)


# --- state keys: GL states keep their keys and plans ----------------------------------------------

def test_default_keys_are_unchanged(ctx):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (1, 2, 3, 1))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (1, 1, 1, 1))
    key = fixedgl.state_key(ctx)
    gl.glLightModeli(gl.FIXEDGL_SPECULAR_MODEL, gl.FIXEDGL_BLINN_PHONG)
    for light in (gl.GL_LIGHT0, gl.GL_LIGHT1):
        gl.glLighti(light, gl.FIXEDGL_ATTENUATION_MODEL, gl.FIXEDGL_ATTENUATION_GL)
        gl.glLightf(light, gl.FIXEDGL_ATTENUATION_RADIUS, 5.0)  # unused under GL's attenuation
    assert fixedgl.state_key(ctx) == key
    assert not key.phong and all(k.falloff is None for k in key.lights)
    assert not key.lights[1].attenuated  # (1, 0, 0): as before, no attenuation computed
    # the extension fields default to the GL values, so a key built without them is the same key
    light_fields = {f.name: getattr(key.lights[1], f.name) for f in fields(LightKey) if f.name != "falloff"}
    assert LightKey(**light_fields) == key.lights[1]
    key_fields = {f.name: getattr(key, f.name) for f in fields(LightingKey) if f.name != "phong"}
    assert LightingKey(**key_fields) == key


def test_extension_keys(ctx):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLighti(gl.GL_LIGHT0, gl.FIXEDGL_ATTENUATION_MODEL, gl.FIXEDGL_ATTENUATION_SMOOTH)
    key = fixedgl.state_key(ctx)
    assert key.lights[0].falloff is None and not key.lights[0].attenuated  # directional: no falloff
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 1))
    key = fixedgl.state_key(ctx)
    assert key.lights[0].falloff == gl.FIXEDGL_ATTENUATION_SMOOTH and key.lights[0].attenuated
    gl.glLightModeli(gl.FIXEDGL_SPECULAR_MODEL, gl.FIXEDGL_PHONG)
    assert fixedgl.state_key(ctx).phong


extension_choices = st.fixed_dictionaries({
    "phong": st.booleans(),
    "models": st.lists(st.sampled_from(MODELS), min_size=8, max_size=8),
    "radii": st.lists(st.floats(0.1, 10), min_size=8, max_size=8),
})


def apply_extensions(choices):
    model = gl.FIXEDGL_PHONG if choices["phong"] else gl.FIXEDGL_BLINN_PHONG
    gl.glLightModeli(gl.FIXEDGL_SPECULAR_MODEL, model)
    for i, (model, radius) in enumerate(zip(choices["models"], choices["radii"])):
        gl.glLighti(gl.GL_LIGHT0 + i, gl.FIXEDGL_ATTENUATION_MODEL, model)
        gl.glLightf(gl.GL_LIGHT0 + i, gl.FIXEDGL_ATTENUATION_RADIUS, radius)


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(lighting_state(), st.sampled_from(PRECISIONS))
def test_explicit_gl_choices_give_bit_identical_results(ctx, state, precision):
    fixedgl.make_current(fixedgl.Context())
    apply(state)
    v, n, c = geometry(state["seed"])
    default = fixedgl.light(v, n, c, precision=precision)
    key = fixedgl.state_key(fixedgl.current_context())
    apply_extensions({"phong": False, "models": [gl.FIXEDGL_ATTENUATION_GL] * 8, "radii": [3.0] * 8})
    assert fixedgl.state_key(fixedgl.current_context()) == key
    explicit = fixedgl.light(v, n, c, precision=precision)
    for a, b in zip(all_colors(default), all_colors(explicit), strict=True):
        assert np.array_equal(a, b)


WORST = [0.0]


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(lighting_state(), extension_choices)
def test_float32_within_2e5_of_float64_with_extensions(ctx, state, choices):
    fixedgl.make_current(fixedgl.Context())
    apply(state)
    apply_extensions(choices)
    v, n, c = geometry(state["seed"])
    fast = fixedgl.light(v, n, c)
    reference = fixedgl.light(v, n, c, precision="float64")
    for f, r in zip(all_colors(fast), all_colors(reference), strict=True):
        assert f.dtype == np.float32 and r.dtype == np.float64
        error = float(np.abs(f - r).max())
        WORST[0] = max(WORST[0], error)
        assert error <= FAST_VS_REFERENCE, error
        assert np.all((r >= 0) & (r <= 1)) and np.all(np.isfinite(f))


# --- energy check --------------------------------------------------------------------------------

def test_energy_check_reports_and_changes_nothing(ctx):
    assert fixedgl.energy_check() == []  # GL's default material: 0.2 + 0.8 + 0 = 1, not > 1
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.7, 0.8, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.5, 0.2, 0.0, 1))
    v, n = [(0, 0, -1), (1, 0, -2)], [(0, 0, 1), (0.6, 0, 0.8)]
    before = fixedgl.light(v, n), fixedgl.light(v, n, precision="float64")
    state = ctx.lighting.front, ctx.lighting.back, ctx.lighting.model, ctx.lighting.lights
    findings = ext.energy_check(ctx)
    assert len(findings) == 2
    assert findings[0].startswith("front material, red:") and "1.6" in findings[0]
    assert findings[1].startswith("front material, green:") and "= 1.1 > 1" in findings[1]
    assert (ctx.lighting.front, ctx.lighting.back, ctx.lighting.model, ctx.lighting.lights) == state
    after = fixedgl.light(v, n), fixedgl.light(v, n, precision="float64")
    for a, b in zip(before, after, strict=True):
        assert np.array_equal(a.primary, b.primary) and np.array_equal(a.secondary, b.secondary)
    gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT, (0.2, 0.2, 0.5, 1))
    assert ext.energy_check(ctx)[-1].startswith("back material, blue:")
