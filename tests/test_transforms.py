"""Matrix stacks, float64 composition, and the transform rules for lights and normals."""

from __future__ import annotations

import numpy as np
import pytest

import fixedgl
import fixedgl.GL as gl
from fixedgl.lighting.eye_space import eye_normals, rescale_factor


def modelview() -> np.ndarray:
    return gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX).T  # back to row-major M with M @ v


def test_translate_rotate_scale_compose_by_right_multiplication():
    gl.glTranslatef(1, 2, 3)
    gl.glRotatef(90, 0, 0, 1)
    gl.glScalef(2, 2, 2)
    # (1, 0, 0) -> scaled (2, 0, 0) -> rotated (0, 2, 0) -> translated (1, 4, 3)
    np.testing.assert_allclose(modelview() @ (1, 0, 0, 1), (1, 4, 3, 1), atol=1e-15)


def test_matrices_are_returned_column_major_like_pyopengl():
    gl.glTranslatef(5, 6, 7)
    m = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    np.testing.assert_array_equal(m[3, :3], (5, 6, 7))  # m[column][row]
    np.testing.assert_array_equal(gl.glGetFloatv(gl.GL_TRANSPOSE_MODELVIEW_MATRIX)[:3, 3], (5, 6, 7))


def test_load_and_mult_matrix_round_trip():
    m = np.arange(16, dtype=np.float64).reshape(4, 4) + np.eye(4) * 20
    gl.glLoadMatrixd(m)  # column-major input, as GL reads it
    np.testing.assert_array_equal(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), m)
    gl.glLoadTransposeMatrixd(m)
    np.testing.assert_array_equal(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), m.T)
    gl.glLoadIdentity()
    gl.glMultMatrixf(m)
    gl.glMultTransposeMatrixf(np.eye(4))
    np.testing.assert_array_equal(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), m)


def test_frustum_and_ortho_match_the_spec_formulas():
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-1, 1, -2, 2, 1, 10)
    p = gl.glGetDoublev(gl.GL_PROJECTION_MATRIX).T
    clip = p @ (0.5, 1.0, -1.0, 1.0)  # a point on the near plane maps to z_ndc = -1
    np.testing.assert_allclose(clip[:3] / clip[3], (0.5, 0.5, -1.0))
    gl.glLoadIdentity()
    gl.glOrtho(0, 4, 0, 2, -1, 1)
    p = gl.glGetDoublev(gl.GL_PROJECTION_MATRIX).T
    np.testing.assert_allclose(p @ (4, 2, -1, 1), (1, 1, 1, 1))


def test_push_pop_restores_the_matrix_per_mode():
    gl.glTranslatef(1, 0, 0)
    gl.glPushMatrix()
    gl.glRotatef(30, 1, 1, 0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPushMatrix()
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glPopMatrix()
    np.testing.assert_array_equal(gl.glGetDoublev(gl.GL_PROJECTION_MATRIX), np.eye(4))
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPopMatrix()
    np.testing.assert_array_equal(modelview(), np.array(
        [[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], dtype=float))


def test_zero_rotation_axis_leaves_matrix_unchanged():
    gl.glRotatef(30, 0, 0, 0)
    np.testing.assert_array_equal(modelview(), np.eye(4))


def test_float64_composition_keeps_far_offsets_exact():
    gl.glTranslated(1e6, 0, 0)
    gl.glRotated(37, 0.3, 0.4, 0.5)
    gl.glRotated(-37, 0.3, 0.4, 0.5)
    gl.glTranslated(-1e6 + 0.125, 0, 0)
    np.testing.assert_allclose(modelview() @ (0, 0, 0, 1), (0.125, 0, 0, 1), atol=1e-9)


def test_light_position_is_transformed_when_specified():
    gl.glTranslatef(1, 2, 3)
    gl.glScalef(2, 2, 2)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (1, 1, 1, 1))
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_POSITION, (1, 1, 1, 0))  # direction: translation has no effect
    gl.glLoadIdentity()  # a later modelview change does not move the light
    np.testing.assert_allclose(gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_POSITION), (3, 4, 5, 1))
    np.testing.assert_allclose(gl.glGetLightfv(gl.GL_LIGHT2, gl.GL_POSITION), (2, 2, 2, 0))


def test_spot_direction_uses_the_upper_3x3_not_its_inverse():
    gl.glTranslatef(10, 10, 10)
    gl.glScalef(2, 3, 4)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (1, 1, 1))
    np.testing.assert_allclose(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION), (2, 3, 4))


def test_normals_use_the_inverse_transpose():
    m = np.diag([2.0, 1.0, 1.0, 1.0])
    # A plane x = y has normal (1, -1, 0); stretched by 2 along x it becomes x = 2y, normal (1, -2, 0).
    n = eye_normals(m, np.array([[1.0, -1.0, 0.0]]), normalize=True, rescale=False)
    np.testing.assert_allclose(n[0], np.array([1, -2, 0]) / np.sqrt(5))


def test_rescale_normal_undoes_uniform_scale():
    m = np.diag([100.0, 100.0, 100.0, 1.0])
    assert rescale_factor(m) == pytest.approx(100.0)
    n = eye_normals(m, np.array([[0.0, 0.6, 0.8]]), normalize=False, rescale=True)
    np.testing.assert_allclose(n[0], (0, 0.6, 0.8))
    unscaled = eye_normals(m, np.array([[0.0, 0.6, 0.8]]), normalize=False, rescale=False)
    np.testing.assert_allclose(unscaled[0], (0, 0.006, 0.008))


def test_normalize_wins_over_rescale():
    m = np.diag([1.0, 1.0, 3.0, 1.0])
    n = eye_normals(m, np.array([[0.0, 3.0, 4.0]]), normalize=True, rescale=True)
    np.testing.assert_allclose(np.linalg.norm(n[0]), 1.0)


def test_lighting_uses_the_modelview_current_at_draw_time():
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0, 0, 0, 1))
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    # Default light: direction (0, 0, 1) in eye space. Rotating the object by 90 degrees about y
    # turns its +x normal towards +z in eye space, fully lit.
    gl.glRotatef(-90, 0, 1, 0)
    lit = fixedgl.light([[0, 0, 0]], [[1, 0, 0]])
    np.testing.assert_allclose(lit.primary[0], (0.8, 0.8, 0.8, 1), atol=1e-6)
