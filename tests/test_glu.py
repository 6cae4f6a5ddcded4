"""fixedgl.GLU: matrix helpers by hand and against numpy, projections, quadric call sequences.

The quadrics are drawn into a :class:`~fixedgl.glu.recording.Recorder` (a stand-in GL module);
``compat_tests/test_glu_quadrics.py`` compares the same calls with the real libGLU.
"""

from __future__ import annotations

import math
import pathlib
import re

import numpy as np
import pytest

import fixedgl
import fixedgl.GL as gl
import fixedgl.GLU as GLU
from fixedgl.glu import drawing_to, target
from fixedgl.glu.recording import Primitive, Recorder

RNG = np.random.default_rng(7)
F32_EPS = float(np.finfo(np.float32).eps)


def projection() -> np.ndarray:
    return gl.glGetDoublev(gl.GL_PROJECTION_MATRIX).T  # row-major P with P @ v


def modelview() -> np.ndarray:
    return gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX).T


def normalized(v) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v)


def look_at_formula(eye, center, up) -> np.ndarray:
    f = normalized(np.subtract(center, eye))
    s = normalized(np.cross(f, up))
    u = np.cross(s, f)
    rotation = np.eye(4)
    rotation[0, :3], rotation[1, :3], rotation[2, :3] = s, u, -f
    translation = np.eye(4)
    translation[:3, 3] = -np.asarray(eye, dtype=np.float64)
    return rotation @ translation


def perspective_formula(fovy, aspect, near, far) -> np.ndarray:
    f = 1 / math.tan(math.radians(fovy) / 2)
    return np.array([[f / aspect, 0, 0, 0], [0, f, 0, 0],
                     [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)], [0, 0, -1, 0]])


# --- matrix helpers ------------------------------------------------------------------------------

def test_ortho2d_is_glortho_with_near_minus_one_far_one():
    gl.glMatrixMode(gl.GL_PROJECTION)
    GLU.gluOrtho2D(0, 640, 0, 480)
    mine = projection()
    gl.glLoadIdentity()
    gl.glOrtho(0, 640, 0, 480, -1, 1)
    np.testing.assert_array_equal(mine, projection())


def test_perspective_by_hand():
    gl.glMatrixMode(gl.GL_PROJECTION)
    GLU.gluPerspective(90, 2, 1, 3)  # cot(45 deg) = 1
    np.testing.assert_allclose(projection(), [[0.5, 0, 0, 0], [0, 1, 0, 0], [0, 0, -2, -3], [0, 0, -1, 0]],
                               atol=1e-15)
    # The near plane maps to z_ndc = -1, the far plane to +1, the frustum's corners to +-1.
    clip = projection() @ (2, 1, -1, 1)
    np.testing.assert_allclose(clip[:3] / clip[3], (1, 1, -1), atol=1e-15)
    clip = projection() @ (0, 0, -3, 1)
    assert clip[2] / clip[3] == pytest.approx(1)


@pytest.mark.parametrize("seed", range(10))
def test_perspective_matches_the_formula_and_glfrustum(seed):
    rng = np.random.default_rng(seed)
    fovy, aspect, near = rng.uniform(5, 170), rng.uniform(0.2, 4), rng.uniform(0.01, 2)
    far = near + rng.uniform(0.5, 500)
    gl.glMatrixMode(gl.GL_PROJECTION)
    GLU.gluPerspective(fovy, aspect, near, far)
    np.testing.assert_allclose(projection(), perspective_formula(fovy, aspect, near, far),
                               rtol=1e-12, atol=1e-15)
    mine = projection()
    top = near * math.tan(math.radians(fovy) / 2)
    gl.glLoadIdentity()
    gl.glFrustum(-top * aspect, top * aspect, -top, top, near, far)
    np.testing.assert_allclose(mine, projection(), rtol=1e-12, atol=1e-15)


def test_perspective_multiplies_onto_the_current_matrix():
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glTranslated(1, 2, 3)
    GLU.gluPerspective(60, 1.5, 0.5, 50)
    translation = np.eye(4)
    translation[:3, 3] = (1, 2, 3)
    np.testing.assert_allclose(projection(), translation @ perspective_formula(60, 1.5, 0.5, 50), rtol=1e-12)


@pytest.mark.parametrize("args", [(0, 1, 1, 2), (60, 0, 1, 2), (60, 1, 2, 2)])
def test_degenerate_perspective_leaves_the_matrix_alone(args):
    gl.glTranslated(1, 2, 3)
    before = modelview()
    GLU.gluPerspective(*args)
    np.testing.assert_array_equal(modelview(), before)
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_look_at_by_hand():
    GLU.gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0)  # the default view moved back: a translation
    np.testing.assert_allclose(modelview(), [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -5], [0, 0, 0, 1]],
                               atol=1e-15)
    gl.glLoadIdentity()
    GLU.gluLookAt(0, 0, 0, 1, 0, 0, 0, 0, 1)  # looking along +x with z up: x -> -z, z -> y
    np.testing.assert_allclose(modelview()[:3, :3], [[0, -1, 0], [0, 0, 1], [-1, 0, 0]], atol=1e-15)


@pytest.mark.parametrize("seed", range(10))
def test_look_at_matches_the_formula(seed):
    rng = np.random.default_rng(100 + seed)
    eye, center, up = rng.uniform(-10, 10, 3), rng.uniform(-10, 10, 3), rng.uniform(-1, 1, 3)
    GLU.gluLookAt(*eye, *center, *up)
    m = modelview()
    np.testing.assert_allclose(m, look_at_formula(eye, center, up), rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(m @ (*eye, 1), (0, 0, 0, 1), atol=1e-12)  # the eye goes to the origin
    seen = m @ (*center, 1)
    np.testing.assert_allclose(seen[:2], 0, atol=1e-12)  # the center onto the -z axis
    assert seen[2] == pytest.approx(-np.linalg.norm(center - eye))


def test_look_at_along_up_gives_a_degenerate_matrix_like_libglu():
    GLU.gluLookAt(0, 0, 5, 0, 0, 0, 0, 0, 1)  # up parallel to the view: side = 0, left as is
    np.testing.assert_allclose(modelview()[:3, :3], [[0, 0, 0], [0, 0, 0], [0, 0, 1]], atol=1e-15)


def test_pick_matrix_by_hand():
    gl.glMatrixMode(gl.GL_PROJECTION)
    GLU.gluPickMatrix(50, 50, 10, 10, (0, 0, 100, 100))  # centre: a pure scale
    np.testing.assert_allclose(projection(), np.diag([10.0, 10.0, 1.0, 1.0]))
    gl.glLoadIdentity()
    GLU.gluPickMatrix(25, 75, 10, 20, [0, 0, 100, 100])
    expected = np.diag([10.0, 5.0, 1.0, 1.0])
    expected[:2, 3] = ((100 - 2 * 25) / 10, (100 - 2 * 75) / 20)
    np.testing.assert_allclose(projection(), expected)


def test_pick_matrix_maps_the_pick_region_onto_the_viewport():
    viewport = np.array([10, 20, 200, 100])
    x, y, dx, dy = 60.0, 90.0, 8.0, 4.0
    gl.glMatrixMode(gl.GL_PROJECTION)
    GLU.gluPickMatrix(x, y, dx, dy, viewport)
    gl.glOrtho(0, 1, 0, 1, -1, 1)
    for corner_x, corner_y, ndc in ((x - dx / 2, y - dy / 2, (-1, -1)), (x + dx / 2, y + dy / 2, (1, 1))):
        ux, uy = (corner_x - viewport[0]) / viewport[2], (corner_y - viewport[1]) / viewport[3]
        clip = projection() @ (ux, uy, 0, 1)
        np.testing.assert_allclose(clip[:2] / clip[3], ndc, atol=1e-12)


def test_pick_matrix_reads_its_viewport_argument_and_ignores_bad_deltas():
    GLU.gluPickMatrix(1, 1, 0, 1, (0, 0, 10, 10))
    GLU.gluPickMatrix(1, 1, 1, -1, (0, 0, 10, 10))
    np.testing.assert_array_equal(modelview(), np.eye(4))
    with pytest.raises(TypeError, match="gluPickMatrix"):
        GLU.gluPickMatrix(1, 1, 1, 1, None)
    with pytest.raises(ValueError, match="gluPickMatrix"):
        GLU.gluPickMatrix(1, 1, 1, 1, (0, 0, 10))


def test_helpers_follow_gl_rules_between_begin_and_end():
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glBegin(gl.GL_POINTS)
    GLU.gluPerspective(60, 1, 1, 10)  # glMultMatrixd is not allowed here: the error is pending
    with pytest.raises(fixedgl.GLError) as raised:
        gl.glEnd()
    assert raised.value.err == gl.GL_INVALID_OPERATION
    np.testing.assert_array_equal(projection(), np.eye(4))


def test_helpers_reject_malformed_arguments():
    with pytest.raises(TypeError, match="gluPerspective"):
        GLU.gluPerspective("60", 1, 1, 10)
    with pytest.raises(TypeError, match="gluLookAt"):
        GLU.gluLookAt(0, 0, 1, 0, 0, 0, 0, None, 0)


def test_helpers_call_the_gl_functions_libglu_calls():
    with drawing_to(Recorder()) as calls:
        GLU.gluOrtho2D(1, 2, 3, 4)
        GLU.gluPerspective(60, 1, 1, 10)
        GLU.gluLookAt(0, 0, 1, 0, 0, 0, 0, 1, 0)
        GLU.gluPickMatrix(5, 5, 2, 2, (0, 0, 10, 10))
    assert calls.names() == ["glOrtho", "glMultMatrixd", "glMultMatrixd", "glTranslated", "glTranslated",
                             "glScaled"]
    assert calls.calls[0] == ("glOrtho", 1.0, 2.0, 3.0, 4.0, -1.0, 1.0)


# --- projections ---------------------------------------------------------------------------------

IDENTITY = np.eye(4)


def test_project_by_hand():
    x, y, z = GLU.gluProject(0.5, -0.5, 0.25, IDENTITY, IDENTITY, (0, 0, 100, 200))
    assert (x, y, z) == (75.0, 50.0, 0.625)
    assert GLU.gluProject(0, 0, 0, IDENTITY, IDENTITY, (10, 20, 100, 200)) == (60.0, 120.0, 0.5)


def _scene(rng):
    proj = perspective_formula(rng.uniform(20, 120), rng.uniform(0.5, 2), rng.uniform(0.1, 1),
                               rng.uniform(5, 50))
    eye = rng.uniform(-5, 5, 3)
    model = look_at_formula(eye, eye + rng.uniform(-1, 1, 3) + (0, 0, -2), (0, 1, 0))
    return model, proj, (int(rng.integers(-20, 20)), int(rng.integers(-20, 20)), 640, 480)


@pytest.mark.parametrize("seed", range(10))
def test_project_matches_the_formula_and_unproject_inverts_it(seed):
    rng = np.random.default_rng(200 + seed)
    model, proj, view = _scene(rng)
    point = rng.uniform(-2, 2, 3)
    clip = proj @ model @ (*point, 1)
    ndc = clip[:3] / clip[3]
    expected = (view[0] + view[2] * (ndc[0] + 1) / 2, view[1] + view[3] * (ndc[1] + 1) / 2, (ndc[2] + 1) / 2)
    # GL's matrices are column-major: pass the transposes (what glGetDoublev would return).
    window = GLU.gluProject(*point, model.T, proj.T, view)
    np.testing.assert_allclose(window, expected, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(GLU.gluUnProject(*window, model.T, proj.T, view), point, rtol=1e-9, atol=1e-9)
    # With clip w 1, gluUnProject4 gives the object point divided by its clip w.
    homogeneous = GLU.gluUnProject4(*window, 1.0, model.T, proj.T, view, 0.0, 1.0)
    np.testing.assert_allclose(np.divide(homogeneous[:3], homogeneous[3]), point, rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(homogeneous[3], 1 / clip[3], rtol=1e-9)


def test_unproject4_maps_the_depth_range():
    view = (0, 0, 10, 10)
    near_far = GLU.gluUnProject4(5, 5, 0.75, 1.0, IDENTITY, IDENTITY, view, 0.5, 1.0)
    assert near_far == (0.0, 0.0, 0.0, 1.0)  # window z 0.75 is the middle of [0.5, 1]


def test_projection_failures_raise_value_error_like_pyopengl():
    perspective = perspective_formula(60, 1, 1, 10).T
    with pytest.raises(ValueError, match="Projection failed"):
        GLU.gluProject(0, 0, 0, IDENTITY, perspective, (0, 0, 10, 10))  # w = 0 at the eye
    with pytest.raises(ValueError, match="Projection failed"):
        GLU.gluUnProject(1, 2, 0.5, np.zeros((4, 4)), perspective, (0, 0, 10, 10))  # singular


def test_project_reads_the_current_matrices():
    gl.glMatrixMode(gl.GL_PROJECTION)
    GLU.gluPerspective(50, 1.25, 0.5, 20)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    GLU.gluLookAt(1, 2, 3, 0, 0, 0, 0, 1, 0)
    view = (0, 0, 320, 200)
    explicit = GLU.gluProject(0.1, 0.2, 0.3, gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX),
                              gl.glGetDoublev(gl.GL_PROJECTION_MATRIX), view)
    assert GLU.gluProject(0.1, 0.2, 0.3, view=view) == explicit
    assert GLU.gluProject(0.1, 0.2, 0.3, None, None, view) == explicit
    flat = list(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX).reshape(-1))
    assert GLU.gluProject(0.1, 0.2, 0.3, flat, proj=None, view=view) == explicit
    assert GLU.gluUnProject(*explicit, view=view) == pytest.approx((0.1, 0.2, 0.3), abs=1e-12)


class _State:
    """A GL stand-in answering the three queries gluProject makes when arguments are omitted."""

    def __init__(self):
        self.queries = []

    def glGetDoublev(self, pname):
        self.queries.append(pname)
        return np.eye(4)

    def glGetIntegerv(self, pname):
        self.queries.append(pname)
        return np.array([0, 0, 100, 100], dtype=np.int32)


def test_omitted_arguments_are_queried_as_pyopengl_does():
    with drawing_to(_State()) as state:
        assert GLU.gluProject(0, 0, 0) == (50.0, 50.0, 0.5)
        assert GLU.gluUnProject(50, 50, 0.5) == (0.0, 0.0, 0.0)
        assert GLU.gluUnProject4(50, 50, 0.5, 1.0) == (0.0, 0.0, 0.0, 1.0)
    assert state.queries == [gl.GL_MODELVIEW_MATRIX, gl.GL_PROJECTION_MATRIX, gl.GL_VIEWPORT] * 3


def test_project_uses_the_gl_viewport():
    gl.glViewport(10, 20, 300, 400)
    assert GLU.gluProject(0, 0, 0) == (160.0, 220.0, 0.5)
    assert GLU.gluUnProject(160, 220, 0.5) == (0.0, 0.0, 0.0)


def test_projection_arguments_are_checked():
    with pytest.raises(ValueError, match="gluProject"):
        GLU.gluProject(0, 0, 0, np.eye(3), IDENTITY, (0, 0, 1, 1))
    with pytest.raises(TypeError, match="gluUnProject"):
        GLU.gluUnProject("x", 0, 0, IDENTITY, IDENTITY, (0, 0, 1, 1))


# --- quadric objects -------------------------------------------------------------------------------

def test_new_quadric_defaults_and_setters():
    q = GLU.gluNewQuadric()
    assert isinstance(q, GLU.GLUquadric)
    assert (q.normals, q.orientation, q.draw_style, q.texture) == (
        GLU.GLU_SMOOTH, GLU.GLU_OUTSIDE, GLU.GLU_FILL, False)
    GLU.gluQuadricNormals(q, GLU.GLU_FLAT)
    GLU.gluQuadricOrientation(q, GLU.GLU_INSIDE)
    GLU.gluQuadricDrawStyle(q, GLU.GLU_SILHOUETTE)
    GLU.gluQuadricTexture(q, gl.GL_TRUE)
    assert (q.normals, q.orientation, q.draw_style, q.texture) == (
        GLU.GLU_FLAT, GLU.GLU_INSIDE, GLU.GLU_SILHOUETTE, True)
    assert repr(q.normals) == "GLU_FLAT"


def test_invalid_enums_and_values_reach_the_error_callback():
    q = GLU.gluNewQuadric()
    errors = []
    GLU.gluQuadricNormals(q, GLU.GLU_FILL)  # no callback yet: silently ignored, as in libGLU
    GLU.gluQuadricCallback(q, GLU.GLU_ERROR, errors.append)
    GLU.gluQuadricNormals(q, GLU.GLU_LINE)
    GLU.gluQuadricDrawStyle(q, GLU.GLU_SMOOTH)
    GLU.gluQuadricOrientation(q, 0)
    assert errors == [GLU.GLU_INVALID_ENUM] * 3
    assert (q.normals, q.draw_style, q.orientation) == (GLU.GLU_SMOOTH, GLU.GLU_FILL, GLU.GLU_OUTSIDE)
    with drawing_to(Recorder()) as calls:
        GLU.gluSphere(q, 1, 1, 4)
        GLU.gluCylinder(q, 1, 1, 0, 4, 1)  # zero length
        GLU.gluDisk(q, 2, 1, 4, 1)  # inner > outer
        GLU.gluPartialDisk(q, 0, 1, 4, 0, 0, 90)
    assert calls.calls == [] and errors[3:] == [GLU.GLU_INVALID_VALUE] * 4
    GLU.gluQuadricCallback(q, GLU.GLU_ERROR, None)
    GLU.gluQuadricNormals(q, 12)
    assert len(errors) == 7
    with pytest.raises(ValueError):
        GLU.gluQuadricCallback(q, GLU.GLU_BEGIN, errors.append)


def test_deleted_and_foreign_quadrics_are_rejected():
    q = GLU.gluNewQuadric()
    GLU.gluDeleteQuadric(q)
    with pytest.raises(ValueError, match="deleted"):
        GLU.gluSphere(q, 1, 8, 8)
    with pytest.raises(TypeError, match="gluSphere"):
        GLU.gluSphere(None, 1, 8, 8)


def record(draw, **state) -> Recorder:
    q = GLU.gluNewQuadric()
    setters = {"normals": GLU.gluQuadricNormals, "orientation": GLU.gluQuadricOrientation,
               "style": GLU.gluQuadricDrawStyle, "texture": GLU.gluQuadricTexture}
    for key, value in state.items():
        setters[key](q, value)
    with drawing_to(Recorder()) as calls:
        draw(q)
    return calls


def shape(primitives: list[Primitive]) -> list[tuple[int, int]]:
    return [(p.mode, len(p)) for p in primitives]


def all_of(primitives: list[Primitive]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    parts = [p.arrays() for p in primitives]
    return tuple(np.concatenate([part[k] for part in parts]) for k in range(3))


# --- gluSphere -------------------------------------------------------------------------------------

def test_sphere_fill_is_two_fans_and_quad_strips():
    prims = record(lambda q: GLU.gluSphere(q, 2.0, 8, 5)).primitives()
    assert shape(prims) == [(gl.GL_TRIANGLE_FAN, 10)] * 2 + [(gl.GL_QUAD_STRIP, 18)] * 3
    assert prims[0].vertices[0] == (0.0, 0.0, 2.0) and prims[1].vertices[0] == (0.0, 0.0, -2.0)


def test_textured_sphere_uses_quad_strips_only():
    prims = record(lambda q: GLU.gluSphere(q, 1.0, 8, 5), texture=True).primitives()
    assert shape(prims) == [(gl.GL_QUAD_STRIP, 18)] * 5
    _, _, tex = all_of(prims)
    np.testing.assert_allclose(sorted(set(tex[:, 0])), [1 - i / 8 for i in range(8, -1, -1)], atol=1e-7)
    np.testing.assert_allclose(sorted(set(tex[:, 1])), [j / 5 for j in range(6)], atol=1e-7)
    # t is 1 at the north pole (+z) and 0 at the south pole; s goes from 1 to 0 around z.
    vertices, _, _ = all_of(prims)
    assert np.all(tex[vertices[:, 2] > 0.99, 1] == 1.0) and np.all(tex[vertices[:, 2] < -0.99, 1] == 0.0)


@pytest.mark.parametrize("style", [GLU.GLU_FILL, GLU.GLU_LINE, GLU.GLU_POINT])
@pytest.mark.parametrize("texture", [False, True])
def test_sphere_vertices_on_the_sphere_and_smooth_normals_radial(style, texture):
    radius = 1.5
    outside = all_of(record(lambda q: GLU.gluSphere(q, radius, 12, 7), style=style, texture=texture)
                     .primitives())
    vertices, normals, _ = outside
    np.testing.assert_allclose(np.linalg.norm(vertices, axis=1), radius, rtol=4 * F32_EPS)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, rtol=4 * F32_EPS)
    np.testing.assert_allclose(normals, vertices / radius, atol=4 * F32_EPS)
    inside = all_of(record(lambda q: GLU.gluSphere(q, radius, 12, 7), style=style, texture=texture,
                           orientation=GLU.GLU_INSIDE).primitives())
    np.testing.assert_allclose(inside[1], -inside[0] / radius, atol=4 * F32_EPS)  # flipped
    assert sorted(map(tuple, inside[0])) == sorted(map(tuple, vertices))  # the same points


def test_inside_orientation_reverses_the_winding():
    outside = record(lambda q: GLU.gluSphere(q, 1, 6, 4)).primitives()
    inside = record(lambda q: GLU.gluSphere(q, 1, 6, 4), orientation=GLU.GLU_INSIDE).primitives()
    for o, i in zip(outside[2:], inside[2:]):  # quad strips: each pair of vertices swapped
        assert o.vertices[0::2] == i.vertices[1::2] and o.vertices[1::2] == i.vertices[0::2]
    assert outside[0].vertices[1:] == inside[0].vertices[:0:-1]  # fans: the rim reversed

    def facing(p: Primitive) -> float:  # signed area of the first triangle of a strip, along its normal
        a, b, c = (np.array(v) for v in p.vertices[:3])
        return float(np.dot(np.cross(b - a, c - a), (a + b + c) / 3))

    assert facing(outside[0]) > 0 > facing(inside[0])


def test_flat_sphere_has_one_normal_per_face():
    calls = record(lambda q: GLU.gluSphere(q, 1.0, 6, 4), normals=GLU.GLU_FLAT)
    prims = calls.primitives()
    strip = prims[2]
    normals = np.array(strip.normals)
    # One glNormal3f per vertex pair, before its second vertex: a quad's last (provoking) vertex
    # carries the face's normal, and the next pair's first vertex keeps it.
    assert calls.names()[calls.names().index("glBegin", 20):].count("glNormal3f") >= 7
    np.testing.assert_array_equal(normals[2::2], normals[1:-1:2])
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, rtol=4 * F32_EPS)
    vertices = np.array(strip.vertices)
    for k in range(1, 7):  # quad k: vertices 2k-2 .. 2k+1; its normal points through its middle
        centre = vertices[2 * k - 2:2 * k + 2].mean(axis=0)
        assert np.dot(normalized(centre), normals[2 * k + 1]) > 0.99


def test_sphere_point_and_line_styles():
    points = record(lambda q: GLU.gluSphere(q, 1, 6, 4), style=GLU.GLU_POINT).primitives()
    assert shape(points) == [(gl.GL_POINTS, 6 * 5)]
    lines = record(lambda q: GLU.gluSphere(q, 1, 6, 4), style=GLU.GLU_LINE).primitives()
    assert shape(lines) == [(gl.GL_LINE_STRIP, 7)] * 3 + [(gl.GL_LINE_STRIP, 5)] * 6  # parallels, meridians
    silhouette = record(lambda q: GLU.gluSphere(q, 1, 6, 4), style=GLU.GLU_SILHOUETTE).primitives()
    assert shape(silhouette) == shape(lines)  # libGLU draws the sphere's silhouette as lines


def test_no_normals_with_glu_none():
    calls = record(lambda q: GLU.gluSphere(q, 1, 6, 4), normals=GLU.GLU_NONE)
    assert "glNormal3f" not in calls.names()
    assert all(n == (0.0, 0.0, 1.0) for p in calls.primitives() for n in p.normals)  # the current normal


def test_slices_and_stacks_are_clamped_like_libglu():
    prims = record(lambda q: GLU.gluSphere(q, 1, 1000, 500), texture=True).primitives()
    assert shape(prims) == [(gl.GL_QUAD_STRIP, 2 * 240)] * 239


def test_values_are_float32():
    calls = record(lambda q: GLU.gluSphere(q, 1 / 3, 7, 5), texture=True)
    values = [v for call in calls.calls for v in call[1:] if isinstance(v, float)]
    assert values and all(float(np.float32(v)) == v for v in values)


# --- gluCylinder -----------------------------------------------------------------------------------

def test_cylinder_surface_normals_and_texcoords():
    base, top, height, slices, stacks = 1.0, 0.25, 2.0, 9, 4
    prims = record(lambda q: GLU.gluCylinder(q, base, top, height, slices, stacks), texture=True).primitives()
    assert shape(prims) == [(gl.GL_QUAD_STRIP, 2 * (slices + 1))] * stacks
    vertices, normals, tex = all_of(prims)
    radius = np.hypot(vertices[:, 0], vertices[:, 1])
    np.testing.assert_allclose(radius, base + (top - base) * vertices[:, 2] / height, atol=4 * F32_EPS)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, rtol=4 * F32_EPS)
    # Normals are perpendicular to the slanted side and point away from the axis.
    radial = vertices[:, :2] / radius[:, None]
    side = np.column_stack([radial * (top - base), np.full(len(radial), height)])
    np.testing.assert_allclose(np.einsum("ij,ij->i", normals, side), 0, atol=1e-6)
    assert np.all(np.einsum("ij,ij->i", normals[:, :2], radial) > 0)
    np.testing.assert_allclose(tex[:, 1], vertices[:, 2] / height, atol=4 * F32_EPS)
    assert tex[:, 0].min() == 0.0 and tex[:, 0].max() == 1.0


def test_inside_cylinder_flips_only_x_and_y_of_the_normals_as_libglu():
    """libGLU's GLU_INSIDE negates the radial part only: a cone's inside normals keep their z."""
    def cylinder(orientation):
        return all_of(record(lambda q: GLU.gluCylinder(q, 1.0, 0.25, 2.0, 9, 4), orientation=orientation)
                      .primitives())

    outside, inside = cylinder(GLU.GLU_OUTSIDE), cylinder(GLU.GLU_INSIDE)
    assert sorted(map(tuple, outside[0])) == sorted(map(tuple, inside[0]))
    by_vertex = {tuple(v): n for v, n in zip(outside[0], outside[1])}
    flipped = np.array([by_vertex[tuple(v)] for v in inside[0]]) * (-1, -1, 1)
    np.testing.assert_array_equal(inside[1], flipped)
    assert np.all(inside[1][:, 2] > 0)


def test_cylinder_styles():
    def cylinder(style):
        return shape(record(lambda q: GLU.gluCylinder(q, 1, 1, 1, 5, 3), style=style).primitives())

    strips = [(gl.GL_LINE_STRIP, 6)]
    assert cylinder(GLU.GLU_LINE) == strips * 4 + [(gl.GL_LINE_STRIP, 4)] * 5  # rings, then lines along z
    assert cylinder(GLU.GLU_SILHOUETTE) == strips * 2 + [(gl.GL_LINE_STRIP, 4)] * 5
    assert cylinder(GLU.GLU_POINT) == [(gl.GL_POINTS, 5 * 4)]


def test_flat_cylinder_normals_are_face_normals():
    prims = record(lambda q: GLU.gluCylinder(q, 1, 1, 1, 4, 1), normals=GLU.GLU_FLAT).primitives()
    normals = np.array(prims[0].normals)
    # A quad of the strip ends at vertex pair k; its normal is at angle 2 pi (k - 1/2) / 4 from +y.
    for k in range(1, 5):
        angle = 2 * math.pi * (k - 0.5) / 4
        np.testing.assert_allclose(normals[2 * k], (math.sin(angle), math.cos(angle), 0), atol=4 * F32_EPS)


# --- gluDisk, gluPartialDisk ---------------------------------------------------------------------

@pytest.mark.parametrize("inner", [0.0, 0.5])
def test_disk_structure_normal_and_texcoords(inner):
    outer, slices, loops = 2.0, 8, 3
    calls = record(lambda q: GLU.gluDisk(q, inner, outer, slices, loops), texture=True)
    assert calls.calls[0] == ("glNormal3f", 0.0, 0.0, 1.0) and calls.names().count("glNormal3f") == 1
    prims = calls.primitives()
    fans = [(gl.GL_TRIANGLE_FAN, slices + 2)] if inner == 0 else []
    assert shape(prims) == fans + [(gl.GL_QUAD_STRIP, 2 * (slices + 1))] * (loops - len(fans))
    vertices, _, tex = all_of(prims)
    assert np.all(vertices[:, 2] == 0)
    radius = np.hypot(vertices[:, 0], vertices[:, 1])
    assert radius.max() == pytest.approx(outer) and radius.min() == pytest.approx(inner, abs=1e-7)
    np.testing.assert_allclose(tex[:, :2], vertices[:, :2] / (2 * outer) + 0.5, atol=4 * F32_EPS)


def test_disk_inside_points_down_and_reverses_the_fan():
    outside = record(lambda q: GLU.gluDisk(q, 0, 1, 6, 1))
    inside = record(lambda q: GLU.gluDisk(q, 0, 1, 6, 1), orientation=GLU.GLU_INSIDE)
    assert inside.calls[0] == ("glNormal3f", 0.0, 0.0, -1.0)
    o, i = outside.primitives()[0], inside.primitives()[0]
    assert o.vertices[1:] == i.vertices[:0:-1]
    a, b, c = (np.array(v) for v in o.vertices[:3])
    assert np.cross(b - a, c - a)[2] > 0  # counter-clockwise seen from +z, where the normal points


def test_partial_disk_sweeps_clockwise_from_plus_y():
    prims = record(lambda q: GLU.gluPartialDisk(q, 0.5, 1.0, 6, 2, 30.0, 90.0),
                   style=GLU.GLU_POINT).primitives()
    vertices, _, _ = all_of(prims)
    angles = np.degrees(np.arctan2(vertices[:, 0], vertices[:, 1]))  # 0 at +y, 90 at +x
    assert shape(prims) == [(gl.GL_POINTS, 7 * 3)]
    assert angles.min() == pytest.approx(30, abs=1e-5) and angles.max() == pytest.approx(120, abs=1e-5)


def test_negative_sweeps_are_normalized_like_libglu():
    a = record(lambda q: GLU.gluPartialDisk(q, 0.2, 1, 5, 2, 30, -90)).calls
    b = record(lambda q: GLU.gluPartialDisk(q, 0.2, 1, 5, 2, -60, 90)).calls
    assert a == b
    full = record(lambda q: GLU.gluDisk(q, 0.2, 1, 5, 2)).calls
    assert record(lambda q: GLU.gluPartialDisk(q, 0.2, 1, 5, 2, 0, 400)).calls == full
    assert record(lambda q: GLU.gluPartialDisk(q, 0.2, 1, 5, 2, 0, -400)).calls == full  # sic


def test_disk_line_and_silhouette_styles():
    def disk(style, sweep):
        calls = record(lambda q: GLU.gluPartialDisk(q, 0.5, 1, 6, 2, 0, sweep), style=style)
        return shape(calls.primitives())

    assert disk(GLU.GLU_SILHOUETTE, 360) == [(gl.GL_LINE_STRIP, 7)] * 2  # outer and inner circles
    assert disk(GLU.GLU_SILHOUETTE, 90) == [(gl.GL_LINE_STRIP, 3)] * 2 + [(gl.GL_LINE_STRIP, 7)] * 2
    assert disk(GLU.GLU_LINE, 360) == [(gl.GL_LINE_STRIP, 7)] * 3 + [(gl.GL_LINE_STRIP, 3)] * 6
    assert disk(GLU.GLU_LINE, 90) == [(gl.GL_LINE_STRIP, 7)] * 3 + [(gl.GL_LINE_STRIP, 3)] * 7
    circle = record(lambda q: GLU.gluDisk(q, 1, 1, 6, 2), style=GLU.GLU_LINE).primitives()
    assert shape(circle) == [(gl.GL_LINE_STRIP, 7)]


# --- drawing through fixedgl.GL --------------------------------------------------------------------

def test_quadrics_look_the_gl_module_up_when_called():
    assert target() is gl
    first, second = Recorder(), Recorder()
    q = GLU.gluNewQuadric()
    with drawing_to(first):
        with drawing_to(second):
            GLU.gluDisk(q, 0, 1, 4, 1)
        GLU.gluSphere(q, 1, 4, 2)
    assert target() is gl
    assert second.names()[:2] == ["glNormal3f", "glBegin"] and "glNormal3f" in first.names()
    assert len(first.primitives()) == 2 and len(second.primitives()) == 1


def test_sphere_drawn_with_fixedgl_gl():
    q = GLU.gluNewQuadric()
    GLU.gluSphere(q, 1.0, 8, 4)  # a complete, valid primitive sequence: no GL error
    assert gl.glGetError() == gl.GL_NO_ERROR
    gl.glBegin(gl.GL_POINTS)
    with pytest.raises(fixedgl.GLError) as raised:  # glBegin inside glBegin, reported at glEnd
        GLU.gluDisk(q, 0, 1, 4, 1)
    assert raised.value.err == gl.GL_INVALID_OPERATION


# --- strings, constants, namespace -----------------------------------------------------------------

def test_error_strings():
    assert GLU.gluErrorString(gl.GL_INVALID_ENUM) == b"invalid enumerant"
    assert GLU.gluErrorString(GLU.GLU_INVALID_VALUE) == b"invalid value"
    assert GLU.gluErrorString(gl.GL_NO_ERROR) == b"no error"
    assert GLU.gluErrorString(GLU.GLU_TESS_ERROR5) == b"a coordinate is too large"
    assert GLU.gluErrorString(GLU.GLU_NURBS_ERROR1) == b"spline order un-supported"
    assert GLU.gluErrorString(12345) is None


def test_get_string_and_check_extension():
    assert GLU.gluGetString(GLU.GLU_VERSION) == b"1.3"
    assert GLU.gluGetString(GLU.GLU_EXTENSIONS) == b""
    assert GLU.gluGetString(0) is None
    assert GLU.gluCheckExtension(b"GL_b", b"GL_a GL_b  GL_c") == gl.GL_TRUE
    assert GLU.gluCheckExtension(b"GL_", b"GL_a GL_b") == gl.GL_FALSE
    assert GLU.gluCheckExtension("GL_a", "GL_a") == gl.GL_TRUE
    assert GLU.gluCheckExtension(b"", b"a  b") == gl.GL_FALSE
    assert GLU.gluCheckExtension(b"a", None) == gl.GL_FALSE


def test_constants_are_pyopengls():
    import importlib.util

    from fixedgl.glu import constants

    spec = importlib.util.find_spec("OpenGL")
    source = (pathlib.Path(spec.origin).parent / "raw" / "GLU" / "constants.py").read_text()
    theirs = {name: float(value) for name, value in
              re.findall(r"^(GLU_\w+) = Constant\( '\1', ([-+0-9.eE]+)\)", source, re.M)}
    ours = {name: float(getattr(constants, name)) for name in dir(constants) if name.startswith("GLU_")}
    assert ours == theirs and len(ours) > 150
    assert (GLU.GLU_SMOOTH, GLU.GLU_FLAT, GLU.GLU_NONE) == (100000, 100001, 100002)
    assert (GLU.GLU_POINT, GLU.GLU_LINE, GLU.GLU_FILL, GLU.GLU_SILHOUETTE) == (100010, 100011, 100012, 100013)
    assert (GLU.GLU_OUTSIDE, GLU.GLU_INSIDE) == (100020, 100021)


def test_star_import_gives_the_pyopengl_names():
    namespace: dict = {}
    exec("from fixedgl.GLU import *", namespace)
    for name in ("gluSphere", "gluCylinder", "gluDisk", "gluPartialDisk", "gluNewQuadric",
                 "gluDeleteQuadric", "gluQuadricNormals", "gluQuadricTexture", "gluQuadricCallback",
                 "gluPerspective", "gluLookAt", "gluOrtho2D", "gluPickMatrix", "gluProject", "gluUnProject",
                 "gluUnProject4", "gluErrorString", "gluGetString", "GLU_SMOOTH", "GLU_TESS_MAX_COORD",
                 "GLUQuadric"):
        assert name in namespace, name
