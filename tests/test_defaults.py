"""Every lighting default of GL 2.1 Tables 2.10 and 6.x, read back through the query API."""

from __future__ import annotations

import numpy as np
import pytest

import fixedgl.GL as gl

LIGHT_DEFAULTS = {
    gl.GL_AMBIENT: (0, 0, 0, 1),
    gl.GL_POSITION: (0, 0, 1, 0),
    gl.GL_SPOT_DIRECTION: (0, 0, -1),
    gl.GL_SPOT_EXPONENT: 0,
    gl.GL_SPOT_CUTOFF: 180,
    gl.GL_CONSTANT_ATTENUATION: 1,
    gl.GL_LINEAR_ATTENUATION: 0,
    gl.GL_QUADRATIC_ATTENUATION: 0,
}


@pytest.mark.parametrize("index", range(8))
@pytest.mark.parametrize("pname", list(LIGHT_DEFAULTS))
def test_light_defaults(index, pname):
    value = gl.glGetLightfv(gl.GL_LIGHT0 + index, pname)
    np.testing.assert_array_equal(value, LIGHT_DEFAULTS[pname])
    assert value.dtype == np.float32


@pytest.mark.parametrize("index", range(8))
def test_light_colors_default(index):
    white_or_black = (1, 1, 1, 1) if index == 0 else (0, 0, 0, 1)
    for pname in (gl.GL_DIFFUSE, gl.GL_SPECULAR):
        np.testing.assert_array_equal(gl.glGetLightfv(gl.GL_LIGHT0 + index, pname), white_or_black)


@pytest.mark.parametrize("face", [gl.GL_FRONT, gl.GL_BACK])
def test_material_defaults(face):
    expected = {
        gl.GL_AMBIENT: (0.2, 0.2, 0.2, 1), gl.GL_DIFFUSE: (0.8, 0.8, 0.8, 1),
        gl.GL_SPECULAR: (0, 0, 0, 1), gl.GL_EMISSION: (0, 0, 0, 1), gl.GL_SHININESS: 0,
        gl.GL_COLOR_INDEXES: (0, 1, 1),
    }
    for pname, value in expected.items():
        np.testing.assert_allclose(gl.glGetMaterialfv(face, pname), value, rtol=1e-7)


def test_light_model_and_color_material_defaults():
    np.testing.assert_allclose(gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT), (0.2, 0.2, 0.2, 1), rtol=1e-7)
    assert gl.glGetBooleanv(gl.GL_LIGHT_MODEL_LOCAL_VIEWER) == 0
    assert gl.glGetBooleanv(gl.GL_LIGHT_MODEL_TWO_SIDE) == 0
    assert gl.glGetIntegerv(gl.GL_LIGHT_MODEL_COLOR_CONTROL) == gl.GL_SINGLE_COLOR
    assert gl.glGetIntegerv(gl.GL_COLOR_MATERIAL_FACE) == gl.GL_FRONT_AND_BACK
    assert gl.glGetIntegerv(gl.GL_COLOR_MATERIAL_PARAMETER) == gl.GL_AMBIENT_AND_DIFFUSE
    assert gl.glGetIntegerv(gl.GL_SHADE_MODEL) == gl.GL_SMOOTH
    assert gl.glGetIntegerv(gl.GL_FRONT_FACE) == gl.GL_CCW
    assert gl.glGetIntegerv(gl.GL_CULL_FACE_MODE) == gl.GL_BACK


def test_current_attribute_defaults():
    np.testing.assert_array_equal(gl.glGetFloatv(gl.GL_CURRENT_COLOR), (1, 1, 1, 1))
    np.testing.assert_array_equal(gl.glGetFloatv(gl.GL_CURRENT_NORMAL), (0, 0, 1))
    np.testing.assert_array_equal(gl.glGetFloatv(gl.GL_CURRENT_TEXTURE_COORDS), (0, 0, 0, 1))


def test_enable_defaults():
    off = [gl.GL_LIGHTING, gl.GL_COLOR_MATERIAL, gl.GL_NORMALIZE, gl.GL_RESCALE_NORMAL,
           gl.GL_CULL_FACE, gl.GL_DEPTH_TEST, *(gl.GL_LIGHT0 + i for i in range(8))]
    for cap in off:
        assert gl.glIsEnabled(cap) == gl.GL_FALSE, cap
    assert gl.glIsEnabled(gl.GL_DITHER) == gl.GL_TRUE


def test_matrix_defaults_and_limits():
    assert gl.glGetIntegerv(gl.GL_MATRIX_MODE) == gl.GL_MODELVIEW
    for pname in (gl.GL_MODELVIEW_MATRIX, gl.GL_PROJECTION_MATRIX, gl.GL_TEXTURE_MATRIX):
        m = gl.glGetFloatv(pname)
        assert m.shape == (4, 4) and m.dtype == np.float32
        np.testing.assert_array_equal(m, np.eye(4))
    assert gl.glGetIntegerv(gl.GL_MAX_LIGHTS) == 8
    assert gl.glGetIntegerv(gl.GL_MAX_MODELVIEW_STACK_DEPTH) == 32
    assert gl.glGetIntegerv(gl.GL_MAX_PROJECTION_STACK_DEPTH) == 32
    assert gl.glGetIntegerv(gl.GL_MAX_TEXTURE_STACK_DEPTH) == 10
    assert gl.glGetIntegerv(gl.GL_MAX_ATTRIB_STACK_DEPTH) == 16
    assert gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH) == 1


def test_query_return_types_follow_pyopengl():
    assert isinstance(gl.glGetIntegerv(gl.GL_MAX_LIGHTS), np.int32)
    assert isinstance(gl.glGetFloatv(gl.GL_MAX_LIGHTS), np.float32)
    assert isinstance(gl.glGetBooleanv(gl.GL_LIGHTING), np.uint8)
    assert gl.glGetDoublev(gl.GL_CURRENT_COLOR).dtype == np.float64
    assert isinstance(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF), np.float32)
    assert isinstance(gl.glGetLightiv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF), np.int32)
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_constants_have_gl_values_and_names():
    assert gl.GL_LIGHT0 == 0x4000 and gl.GL_LIGHTING == 0x0B50
    assert gl.GL_SEPARATE_SPECULAR_COLOR == 0x81FA and gl.GL_RESCALE_NORMAL == 0x803A
    assert repr(gl.GL_LIGHT0) == "GL_LIGHT0"
