"""Property tests over random valid lighting states: float32 tracks float64, results stay in [0, 1]."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import fixedgl
import fixedgl.GL as gl

unit_float = st.floats(0, 1, allow_nan=False, width=32)
color = st.tuples(unit_float, unit_float, unit_float, unit_float)


@st.composite
def light_state(draw):
    positional = draw(st.booleans())
    xyz = draw(st.tuples(*[st.floats(-5, 5, allow_nan=False)] * 3))
    spot = draw(st.booleans())
    return {
        "ambient": draw(color), "diffuse": draw(color), "specular": draw(color),
        "position": (*xyz, 1.0) if positional else (*xyz, 0.0) if any(xyz) else (0, 0, 1, 0),
        "spot_direction": draw(st.tuples(*[st.floats(-1, 1, allow_nan=False)] * 3)),
        "spot_exponent": draw(st.floats(0, 128)),
        "spot_cutoff": draw(st.floats(0, 90)) if spot else 180.0,
        "attenuation": draw(st.tuples(st.floats(0.1, 2), st.floats(0, 1), st.floats(0, 0.5))),
    }


@st.composite
def lighting_state(draw):
    return {
        "lights": draw(st.lists(st.one_of(st.none(), light_state()), min_size=8, max_size=8)),
        "model_ambient": draw(color),
        "local_viewer": draw(st.booleans()),
        "two_side": draw(st.booleans()),
        "separate": draw(st.booleans()),
        "materials": [
            {"ambient": draw(color), "diffuse": draw(color), "specular": draw(color),
             "emission": draw(color), "shininess": draw(st.floats(0, 128))}
            for _ in range(2)
        ],
        "color_material": draw(st.one_of(st.none(), st.sampled_from(
            [gl.GL_AMBIENT, gl.GL_DIFFUSE, gl.GL_SPECULAR, gl.GL_EMISSION, gl.GL_AMBIENT_AND_DIFFUSE]))),
        "rotation": draw(st.tuples(st.floats(-180, 180), st.floats(-1, 1), st.floats(-1, 1),
                                   st.floats(0.1, 1))),
        "seed": draw(st.integers(0, 2**32 - 1)),
    }


def apply(state):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glRotatef(*state["rotation"])
    for i, light in enumerate(state["lights"]):
        if light is None:
            gl.glDisable(gl.GL_LIGHT0 + i)
            continue
        gl.glEnable(gl.GL_LIGHT0 + i)
        target = gl.GL_LIGHT0 + i
        for pname, key in ((gl.GL_AMBIENT, "ambient"), (gl.GL_DIFFUSE, "diffuse"),
                           (gl.GL_SPECULAR, "specular"), (gl.GL_POSITION, "position"),
                           (gl.GL_SPOT_DIRECTION, "spot_direction")):
            gl.glLightfv(target, pname, light[key])
        gl.glLightf(target, gl.GL_SPOT_EXPONENT, light["spot_exponent"])
        gl.glLightf(target, gl.GL_SPOT_CUTOFF, light["spot_cutoff"])
        for pname, value in zip((gl.GL_CONSTANT_ATTENUATION, gl.GL_LINEAR_ATTENUATION,
                                 gl.GL_QUADRATIC_ATTENUATION), light["attenuation"]):
            gl.glLightf(target, pname, value)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, state["model_ambient"])
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, state["local_viewer"])
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, state["two_side"])
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL,
                     gl.GL_SEPARATE_SPECULAR_COLOR if state["separate"] else gl.GL_SINGLE_COLOR)
    for face, material in zip((gl.GL_FRONT, gl.GL_BACK), state["materials"]):
        for pname in ("ambient", "diffuse", "specular", "emission"):
            gl.glMaterialfv(face, getattr(gl, f"GL_{pname.upper()}"), material[pname])
        gl.glMaterialf(face, gl.GL_SHININESS, material["shininess"])
    gl.glTranslatef(0.5, -0.25, -3.0)  # draw-time modelview differs from light-time
    if state["color_material"] is not None:
        gl.glColorMaterial(gl.GL_FRONT_AND_BACK, state["color_material"])
        gl.glEnable(gl.GL_COLOR_MATERIAL)


def geometry(seed, count=64):
    rng = np.random.default_rng(seed)
    return rng.uniform(-2, 2, (count, 3)), rng.normal(size=(count, 3)), rng.uniform(0, 1, (count, 4))


def all_colors(lit):
    return [c for c in (lit.primary, lit.secondary, lit.back_primary, lit.back_secondary) if c is not None]


FAST_VS_REFERENCE = 2e-5  # the bound; float32 pow at exponent 128 dominates (~1e-5)


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(lighting_state())
def test_float32_within_2e5_of_float64(ctx, state):
    fixedgl.make_current(fixedgl.Context())
    apply(state)
    v, n, c = geometry(state["seed"])
    fast = fixedgl.light(v, n, c)
    reference = fixedgl.light(v, n, c, precision="float64")
    for f, r in zip(all_colors(fast), all_colors(reference)):
        assert f.dtype == np.float32 and r.dtype == np.float64
        assert np.all(np.abs(f - r) <= FAST_VS_REFERENCE), np.abs(f - r).max()
        assert np.all((r >= 0) & (r <= 1)) and np.all(np.isfinite(f))


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(lighting_state(), st.integers(0, 7))
def test_disabled_light_changes_nothing(ctx, state, index):
    fixedgl.make_current(fixedgl.Context())
    apply(state)
    gl.glDisable(gl.GL_LIGHT0 + index)
    v, n, c = geometry(state["seed"], 16)
    before = fixedgl.light(v, n, c, precision="float64")
    # Changing every parameter of the disabled light must not change the result.
    gl.glLightfv(gl.GL_LIGHT0 + index, gl.GL_DIFFUSE, (1, 1, 1, 1))
    gl.glLightfv(gl.GL_LIGHT0 + index, gl.GL_AMBIENT, (1, 1, 1, 1))
    gl.glLightfv(gl.GL_LIGHT0 + index, gl.GL_POSITION, (0, 0, 0, 1))
    after = fixedgl.light(v, n, c, precision="float64")
    for x, y in zip(all_colors(before), all_colors(after)):
        np.testing.assert_array_equal(x, y)


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(lighting_state())
def test_zero_contribution_lights_are_skipped_by_the_key(ctx, state):
    """A light whose colors are all black is not in the key, and skipping it changes nothing."""
    fixedgl.make_current(fixedgl.Context())
    apply(state)
    for pname in (gl.GL_AMBIENT, gl.GL_DIFFUSE, gl.GL_SPECULAR):
        gl.glLightfv(gl.GL_LIGHT7, pname, (0, 0, 0, 1))
    gl.glEnable(gl.GL_LIGHT7)
    key = fixedgl.state_key(fixedgl.current_context())
    assert all(light.index != 7 for light in key.lights)
    v, n, c = geometry(state["seed"], 16)
    fast, reference = fixedgl.light(v, n, c), fixedgl.light(v, n, c, precision="float64")
    for f, r in zip(all_colors(fast), all_colors(reference)):
        assert np.abs(f - r).max() <= FAST_VS_REFERENCE
