"""GL errors (REFERENCE.md section 1): the right code, no state change, PyOpenGL's raising rules."""

from __future__ import annotations

import numpy as np
import pytest

import fixedgl
import fixedgl.GL as gl

# (call, arguments, expected error). Each erroring call must also leave the state untouched.
BAD_CALLS = [
    ("glLightf", (gl.GL_LIGHT0 + 8, gl.GL_SPOT_EXPONENT, 1.0), gl.GL_INVALID_ENUM),
    ("glLightfv", (gl.GL_LIGHT0 - 1, gl.GL_DIFFUSE, (1, 1, 1, 1)), gl.GL_INVALID_ENUM),
    ("glLightfv", (gl.GL_LIGHT0, gl.GL_SHININESS, (1,)), gl.GL_INVALID_ENUM),
    ("glLightf", (gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, -0.5), gl.GL_INVALID_VALUE),
    ("glLightf", (gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 128.5), gl.GL_INVALID_VALUE),
    ("glLightf", (gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 90.0001), gl.GL_INVALID_VALUE),
    ("glLightf", (gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 179.0), gl.GL_INVALID_VALUE),
    ("glLightf", (gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, -1.0), gl.GL_INVALID_VALUE),
    ("glLighti", (gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 181), gl.GL_INVALID_VALUE),
    ("glLightf", (gl.GL_LIGHT0, gl.GL_CONSTANT_ATTENUATION, -1.0), gl.GL_INVALID_VALUE),
    ("glLightf", (gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, -1e-9), gl.GL_INVALID_VALUE),
    ("glLightf", (gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, -2.0), gl.GL_INVALID_VALUE),
    ("glMaterialf", (gl.GL_LIGHT0, gl.GL_SHININESS, 1.0), gl.GL_INVALID_ENUM),
    ("glMaterialfv", (gl.GL_FRONT, gl.GL_POSITION, (1, 1, 1, 1)), gl.GL_INVALID_ENUM),
    ("glMaterialf", (gl.GL_FRONT, gl.GL_SHININESS, 128.01), gl.GL_INVALID_VALUE),
    ("glMaterialfv", (gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, (200,)), gl.GL_INVALID_VALUE),
    ("glMateriali", (gl.GL_BACK, gl.GL_SHININESS, -1), gl.GL_INVALID_VALUE),
    ("glLightModeli", (gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_LIGHT0), gl.GL_INVALID_ENUM),
    ("glLightModelf", (0x1234, 1.0), gl.GL_INVALID_ENUM),
    ("glLightModelfv", (gl.GL_SHININESS, (1, 1, 1, 1)), gl.GL_INVALID_ENUM),
    ("glColorMaterial", (gl.GL_FRONT, gl.GL_SHININESS), gl.GL_INVALID_ENUM),
    ("glColorMaterial", (gl.GL_LIGHT0, gl.GL_DIFFUSE), gl.GL_INVALID_ENUM),
    ("glEnable", (0x1234,), gl.GL_INVALID_ENUM),
    ("glDisable", (gl.GL_LIGHT0 + 8,), gl.GL_INVALID_ENUM),
    ("glShadeModel", (gl.GL_LIGHT0,), gl.GL_INVALID_ENUM),
    ("glFrontFace", (gl.GL_FRONT,), gl.GL_INVALID_ENUM),
    ("glCullFace", (gl.GL_CCW,), gl.GL_INVALID_ENUM),
    ("glMatrixMode", (gl.GL_LIGHT0,), gl.GL_INVALID_ENUM),
    ("glFrustum", (0, 0, -1, 1, 1, 2), gl.GL_INVALID_VALUE),
    ("glFrustum", (-1, 1, -1, 1, 0, 2), gl.GL_INVALID_VALUE),
    ("glFrustum", (-1, 1, -1, 1, 1, -2), gl.GL_INVALID_VALUE),
    ("glFrustum", (-1, 1, 1, 1, 1, 2), gl.GL_INVALID_VALUE),
    ("glOrtho", (0, 1, 0, 1, 2, 2), gl.GL_INVALID_VALUE),
    ("glPopMatrix", (), gl.GL_STACK_UNDERFLOW),
    ("glPopAttrib", (), gl.GL_STACK_UNDERFLOW),
    ("glEnd", (), gl.GL_INVALID_OPERATION),
    ("glBegin", (0x20,), gl.GL_INVALID_ENUM),
    ("glGetLightfv", (gl.GL_LIGHT0, gl.GL_SHININESS), gl.GL_INVALID_ENUM),
    ("glGetLightfv", (gl.GL_LIGHT0 + 9, gl.GL_DIFFUSE), gl.GL_INVALID_ENUM),
    ("glGetMaterialfv", (gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT), gl.GL_INVALID_ENUM),
    ("glGetMaterialfv", (gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE), gl.GL_INVALID_ENUM),
    ("glGetFloatv", (0x1234,), gl.GL_INVALID_ENUM),
    ("glIsEnabled", (0x1234,), gl.GL_INVALID_ENUM),
]


def snapshot(ctx):
    """Everything an erroring call could have changed, as comparable values."""
    return (ctx.lighting.lights, ctx.lighting.front, ctx.lighting.back, ctx.lighting.model,
            ctx.lighting.color_material, ctx.lighting.shade_model, ctx.current, dict(ctx.enabled),
            ctx.polygon, ctx.matrix_mode, [s.top.tobytes() for s in ctx.stacks.values()],
            [s.depth for s in ctx.stacks.values()], len(ctx.attrib_stack), ctx.begin_mode)


@pytest.mark.parametrize("name, args, code", BAD_CALLS, ids=[f"{c[0]}{c[1]}" for c in BAD_CALLS])
def test_bad_call_raises_and_changes_nothing(ctx, name, args, code):
    before = snapshot(ctx)
    with pytest.raises(fixedgl.GLError) as caught:
        getattr(gl, name)(*args)
    assert caught.value.err == code
    assert caught.value.baseOperation is getattr(gl, name)
    assert caught.value.description  # b'invalid enumerant' etc., as gluErrorString
    assert snapshot(ctx) == before
    assert gl.glGetError() == gl.GL_NO_ERROR  # raising read the flag, as PyOpenGL's checker does


@pytest.mark.parametrize("name, args, code", BAD_CALLS, ids=[f"{c[0]}{c[1]}" for c in BAD_CALLS])
def test_bad_call_unchecked_records(ctx, unchecked, name, args, code):
    before = snapshot(ctx)
    getattr(gl, name)(*args)
    assert snapshot(ctx) == before
    assert gl.glGetError() == code
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_glerror_is_pyopengls_class_when_available():
    from OpenGL.error import GLError as PyOpenGLError  # PyOpenGL is a dependency

    with pytest.raises(PyOpenGLError):
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 100.0)


def test_first_error_is_kept_until_read(unchecked):
    gl.glEnable(0x1234)
    gl.glEnd()
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 100.0)
    assert gl.glGetError() == gl.GL_INVALID_ENUM
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_pyopengl_switch_turns_checking_off(monkeypatch):
    import types

    fake = types.ModuleType("OpenGL")
    fake.ERROR_CHECKING = False
    monkeypatch.setitem(__import__("sys").modules, "OpenGL", fake)
    gl.glEnable(0x1234)  # recorded, not raised
    assert gl.glGetError() == gl.GL_INVALID_ENUM


FORBIDDEN_INSIDE_BEGIN = [
    ("glLightf", (gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 1.0)),
    ("glLightfv", (gl.GL_LIGHT0, gl.GL_POSITION, (1, 2, 3, 1))),
    ("glLightModeli", (gl.GL_LIGHT_MODEL_TWO_SIDE, 1)),
    ("glColorMaterial", (gl.GL_FRONT, gl.GL_DIFFUSE)),
    ("glGetFloatv", (gl.GL_CURRENT_COLOR,)),
    ("glGetLightfv", (gl.GL_LIGHT0, gl.GL_DIFFUSE)),
    ("glGetMaterialfv", (gl.GL_FRONT, gl.GL_DIFFUSE)),
    ("glIsEnabled", (gl.GL_LIGHTING,)),
    ("glEnable", (gl.GL_LIGHTING,)),
    ("glMatrixMode", (gl.GL_PROJECTION,)),
    ("glTranslatef", (1, 2, 3)),
    ("glPushMatrix", ()),
    ("glPushAttrib", (gl.GL_LIGHTING_BIT,)),
    ("glShadeModel", (gl.GL_FLAT,)),
    ("glGetError", ()),
    ("glBegin", (gl.GL_POINTS,)),
]


@pytest.mark.parametrize("name, args", FORBIDDEN_INSIDE_BEGIN, ids=[c[0] for c in FORBIDDEN_INSIDE_BEGIN])
def test_forbidden_inside_begin_is_reported_at_end(ctx, name, args):
    gl.glBegin(gl.GL_TRIANGLES)
    before = snapshot(ctx)
    getattr(gl, name)(*args)  # PyOpenGL does not check errors inside a primitive
    assert snapshot(ctx) == before
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glEnd()
    assert caught.value.err == gl.GL_INVALID_OPERATION
    assert caught.value.baseOperation is gl.glEnd
    assert ctx.begin_mode is None


def test_allowed_inside_begin(ctx):
    gl.glBegin(gl.GL_POINTS)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.5, 0.5, 0.5, 1))
    gl.glNormal3f(1, 0, 0)
    gl.glColor3f(0.25, 0.5, 0.75)
    gl.glEnd()
    np.testing.assert_array_equal(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE), (0.5, 0.5, 0.5, 1))
    np.testing.assert_array_equal(gl.glGetFloatv(gl.GL_CURRENT_NORMAL), (1, 0, 0))


def test_value_error_inside_begin_reported_at_end():
    gl.glBegin(gl.GL_POINTS)
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 500.0)
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glEnd()
    assert caught.value.err == gl.GL_INVALID_VALUE


def test_nan_parameters_are_accepted_like_mesa():
    # Mesa's range checks are ordered comparisons, which NaN passes; no error is raised.
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, float("nan"))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, float("nan"))
    gl.glNormal3f(float("nan"), float("inf"), 0.0)
    assert np.isnan(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS))


def test_boundary_values_are_valid():
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 90.0)
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 0.0)
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 180.0)
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, 128.0)
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_EXPONENT, -0.0)
    gl.glMaterialf(gl.GL_BACK, gl.GL_SHININESS, 128.0)
    gl.glLightf(gl.GL_LIGHT1, gl.GL_QUADRATIC_ATTENUATION, 0.0)


def test_stack_overflow():
    for _ in range(31):
        gl.glPushMatrix()
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glPushMatrix()
    assert caught.value.err == gl.GL_STACK_OVERFLOW
    assert gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH) == 32
    gl.glMatrixMode(gl.GL_TEXTURE)
    for _ in range(9):
        gl.glPushMatrix()
    with pytest.raises(fixedgl.GLError):
        gl.glPushMatrix()
    for _ in range(16):
        gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
    with pytest.raises(fixedgl.GLError) as caught:
        gl.glPushAttrib(gl.GL_LIGHTING_BIT)
    assert caught.value.err == gl.GL_STACK_OVERFLOW


MALFORMED = [
    ("glLightfv", (gl.GL_LIGHT0, gl.GL_POSITION, (1, 2)), ValueError),
    ("glLightfv", (gl.GL_LIGHT0, gl.GL_DIFFUSE, "red"), TypeError),
    ("glLightf", (gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, "x"), TypeError),
    ("glLightf", (gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, (1, 2)), ValueError),
    ("glMaterialfv", (gl.GL_FRONT, gl.GL_DIFFUSE, [0.1, None, 0, 1]), TypeError),
    ("glColor3f", (1, 2), TypeError),
    ("glColor3fv", ((1, 2),), ValueError),
    ("glColor3ub", (256, 0, 0), ValueError),
    ("glNormal3b", (0.5, 0, 0), ValueError),
    ("glLoadMatrixf", (np.eye(3),), ValueError),
    ("glTranslatef", ("1", 0, 0), TypeError),
]


@pytest.mark.parametrize("name, args, kind", MALFORMED, ids=[m[0] for m in MALFORMED])
def test_malformed_arguments_are_python_errors_naming_the_call(ctx, name, args, kind):
    before = snapshot(ctx)
    with pytest.raises(kind, match=name):
        getattr(gl, name)(*args)
    assert snapshot(ctx) == before
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_light_rejects_bad_arrays():
    with pytest.raises(ValueError, match="fixedgl.light"):
        fixedgl.light(np.zeros((4, 2)), np.zeros((4, 3)))
    with pytest.raises(ValueError, match="rows"):
        fixedgl.light(np.zeros((4, 3)), np.zeros((5, 3)))
    with pytest.raises(ValueError, match="precision"):
        fixedgl.light(np.zeros((4, 3)), precision="float16")
