"""Every test runs on a fresh fixedgl context with PyOpenGL-style error checking on."""

from __future__ import annotations

import numpy as np
import pytest

import fixedgl
import fixedgl.GL as gl


@pytest.fixture(autouse=True)
def ctx():
    context = fixedgl.Context()
    fixedgl.make_current(context)
    checking = fixedgl.ERROR_CHECKING
    fixedgl.ERROR_CHECKING = True
    yield context
    fixedgl.ERROR_CHECKING = checking
    fixedgl.make_current(None)


@pytest.fixture
def unchecked():
    """Error checking off: errors are only recorded for glGetError."""
    fixedgl.ERROR_CHECKING = False
    yield
    fixedgl.ERROR_CHECKING = True


def lecture_scene() -> None:
    """The course's example state: local light below the scene, red shiny material, local viewer."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, -10.0, 0.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.1, 0.1, 0.1, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, (1.0, 0.0, 0.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 50.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_TRUE)


def unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v)
