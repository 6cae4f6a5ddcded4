"""Transforms at specification time, and the matrices glGet returns after composing.

``glLightfv(GL_POSITION)`` is multiplied by the modelview current at the call, and
``GL_SPOT_DIRECTION`` by its upper-left 3x3; ``glGetLightfv`` returns the eye-space values.
Matrices are compared as floats (see the tolerance note in ``compat_tests.mesa``).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from compat_tests.mesa import GLModule, SceneFunction, add_scene, scene
from compat_tests.scenes.common import errors, get, matrices

Call = Callable[[GLModule], Any]

# Column-major, as glLoadMatrixf takes it: an affine matrix with rotation, shear and translation.
GENERAL = (0.8, 0.2, -0.1, 0.0, -0.3, 0.9, 0.4, 0.0, 0.5, -0.2, 1.1, 0.0, 1.5, -2.0, 3.0, 1.0)
# A projective one (bottom row not (0, 0, 0, 1)).
PROJECTIVE = (1.0, 0.0, 0.0, 0.25, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0, -0.5, 0.0, 1.0, 0.0, 2.0)

MODELVIEWS: dict[str, Call] = {
    "identity": lambda gl: None,
    "translate": lambda gl: gl.glTranslatef(1.0, 2.0, 3.0),
    "rotate_z_90": lambda gl: gl.glRotatef(90.0, 0.0, 0.0, 1.0),
    "rotate_axis_30": lambda gl: gl.glRotatef(30.0, 1.0, 1.0, 1.0),
    "rotate_unnormalized_axis": lambda gl: gl.glRotatef(-45.0, 0.0, 3.0, 4.0),
    "rotated": lambda gl: gl.glRotated(123.0, -1.0, 0.5, 0.25),
    "scale_uniform": lambda gl: gl.glScalef(2.0, 2.0, 2.0),
    "scale_nonuniform": lambda gl: gl.glScalef(2.0, 3.0, 0.5),
    "scale_negative": lambda gl: gl.glScaled(-1.0, 1.0, -2.0),
    "translated_rotated_scaled": lambda gl: (gl.glTranslated(-1.0, 0.5, 4.0),
                                             gl.glRotatef(60.0, 0.0, 1.0, 0.0),
                                             gl.glScalef(1.0, 2.0, 3.0)),
    "load_matrix": lambda gl: gl.glLoadMatrixf(GENERAL),
    "load_matrixd": lambda gl: gl.glLoadMatrixd(GENERAL),
    "mult_matrix": lambda gl: (gl.glTranslatef(0.0, 1.0, 0.0), gl.glMultMatrixf(GENERAL)),
    "mult_matrixd": lambda gl: (gl.glRotatef(45.0, 1.0, 0.0, 0.0), gl.glMultMatrixd(GENERAL)),
    "load_transpose": lambda gl: gl.glLoadTransposeMatrixf(GENERAL),
    "load_transposed": lambda gl: gl.glLoadTransposeMatrixd(GENERAL),
    "mult_transpose": lambda gl: (gl.glScalef(2.0, 1.0, 1.0), gl.glMultTransposeMatrixf(GENERAL)),
    "mult_transposed": lambda gl: (gl.glScalef(1.0, 1.0, 2.0), gl.glMultTransposeMatrixd(GENERAL)),
    "projective": lambda gl: gl.glLoadMatrixf(PROJECTIVE),
    "frustum": lambda gl: gl.glFrustum(-1.0, 1.0, -0.5, 0.5, 1.0, 10.0),
    "ortho": lambda gl: gl.glOrtho(-2.0, 2.0, -1.0, 3.0, -1.0, 5.0),
    "push_pop": lambda gl: (gl.glTranslatef(5.0, 0.0, 0.0), gl.glPushMatrix(), gl.glScalef(3.0, 3.0, 3.0),
                            gl.glPopMatrix()),
    "load_identity": lambda gl: (gl.glTranslatef(5.0, 0.0, 0.0), gl.glLoadIdentity()),
}

POSITIONS = ((1.0, 0.0, 0.0, 1.0), (0.0, 0.0, 1.0, 0.0), (1.0, -2.0, 3.0, 2.0), (0.5, 0.25, -1.0, 0.0))
DIRECTIONS = ((0.0, 0.0, -1.0), (1.0, 2.0, 3.0), (0.0, -1.0, 0.0))


def _specification_time(setup: Call) -> SceneFunction:
    """Set positions and spot directions of several lights under a modelview; read them back."""

    def run(gl: GLModule) -> Any:
        setup(gl)
        for i, position in enumerate(POSITIONS):
            gl.glLightfv(gl.GL_LIGHT0 + i, gl.GL_POSITION, position)
        for i, direction in enumerate(DIRECTIONS):
            gl.glLightfv(gl.GL_LIGHT0 + 4 + i, gl.GL_SPOT_DIRECTION, direction)
        return {
            "errors": errors(gl),
            "positions": [gl.glGetLightfv(gl.GL_LIGHT0 + i, gl.GL_POSITION) for i in range(4)],
            "directions": [gl.glGetLightfv(gl.GL_LIGHT0 + 4 + i, gl.GL_SPOT_DIRECTION) for i in range(3)],
            "modelview": get(gl, "GL_MODELVIEW_MATRIX"),
        }

    return run


for _label, _setup in MODELVIEWS.items():
    add_scene(f"transform_at_specification-{_label}", _specification_time(_setup))


@scene(name="transform_later_modelview_changes_nothing")
def _later_modelview_changes_nothing(gl: GLModule) -> Any:
    gl.glTranslatef(1.0, 2.0, 3.0)
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_POSITION, (1.0, 1.0, 1.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT2, gl.GL_SPOT_DIRECTION, (1.0, 0.0, 0.0))
    gl.glLoadIdentity()
    gl.glRotatef(90.0, 0.0, 1.0, 0.0)
    return {"position": gl.glGetLightfv(gl.GL_LIGHT2, gl.GL_POSITION),
            "direction": gl.glGetLightfv(gl.GL_LIGHT2, gl.GL_SPOT_DIRECTION), "errors": errors(gl)}


@scene(name="transform_uses_modelview_in_other_modes")
def _uses_modelview_in_other_modes(gl: GLModule) -> Any:
    """The modelview applies even while another matrix mode is current."""
    gl.glTranslatef(0.0, 0.0, -5.0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glScalef(10.0, 10.0, 10.0)
    gl.glLightfv(gl.GL_LIGHT3, gl.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glRotatef(90.0, 1.0, 0.0, 0.0)
    gl.glLightfv(gl.GL_LIGHT3, gl.GL_SPOT_DIRECTION, (0.0, 1.0, 0.0))
    return {"position": gl.glGetLightfv(gl.GL_LIGHT3, gl.GL_POSITION),
            "direction": gl.glGetLightfv(gl.GL_LIGHT3, gl.GL_SPOT_DIRECTION), "errors": errors(gl)}


@scene(name="transform_integer_position_under_modelview")
def _position_iv_under_modelview(gl: GLModule) -> Any:
    gl.glTranslatef(0.5, 1.0, -2.0)
    gl.glScalef(2.0, 2.0, 2.0)
    gl.glLightiv(gl.GL_LIGHT1, gl.GL_POSITION, (1, 2, 3, 1))
    gl.glLightiv(gl.GL_LIGHT1, gl.GL_SPOT_DIRECTION, (0, 1, 0))
    light = gl.GL_LIGHT1
    return {"fv": [gl.glGetLightfv(light, gl.GL_POSITION), gl.glGetLightfv(light, gl.GL_SPOT_DIRECTION)],
            "iv": [gl.glGetLightiv(light, gl.GL_POSITION), gl.glGetLightiv(light, gl.GL_SPOT_DIRECTION)],
            "errors": errors(gl)}


# --- matrices after composing, in every mode -------------------------------------------------

def _compose(mode: str, setup: Call) -> SceneFunction:
    def run(gl: GLModule) -> Any:
        gl.glMatrixMode(getattr(gl, mode))
        setup(gl)
        return {"errors": errors(gl), "matrices": matrices(gl),
                "transpose": get(gl, f"GL_TRANSPOSE_{mode[3:]}_MATRIX"),
                "double": get(gl, f"GL_{mode[3:]}_MATRIX", "glGetDoublev"),
                "mode": get(gl, "GL_MATRIX_MODE", "glGetIntegerv")}

    return run


for _mode in ("GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE"):
    for _label in ("translated_rotated_scaled", "mult_matrix", "mult_transpose", "frustum", "ortho",
                   "projective", "push_pop"):
        add_scene(f"matrix_compose-{_mode}-{_label}", _compose(_mode, MODELVIEWS[_label]))


@scene(name="matrix_compose-perspective_camera")
def _perspective_camera(gl: GLModule) -> Any:
    """A typical set-up: a frustum projection and a camera modelview, then a light."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.1, 0.1, -0.075, 0.075, 0.1, 100.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, -1.0, -6.0)
    gl.glRotatef(25.0, 1.0, 0.0, 0.0)
    gl.glRotatef(-40.0, 0.0, 1.0, 0.0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (3.0, 5.0, 2.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (-3.0, -5.0, -2.0))
    return {"matrices": matrices(gl), "position": gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_POSITION),
            "direction": gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION), "errors": errors(gl)}
