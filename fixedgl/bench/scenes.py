"""The benchmark scenes as functions of a GL module, so Mesa and fixedgl get the same calls."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

GLModule = Any


def directional_diffuse(gl: GLModule) -> None:
    """(a) one directional light, diffuse only."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 1.0, 0.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (0.0, 0.0, 0.0, 1.0))
    gl.glEnable(gl.GL_NORMALIZE)


def lecture(gl: GLModule) -> None:
    """(b) the lecture's state: local light at (0, -10, 0, 1), local viewer, shininess 50."""
    from fixedgl.demos import lecture_state

    lecture_state(gl)
    gl.glEnable(gl.GL_NORMALIZE)


def spot_lights(gl: GLModule, enabled: int = 8) -> None:
    """Scene (c)'s lights, all eight set, the first ``enabled`` of them on: attenuated spots,
    local viewer, two-sided. The light-count sweep varies ``enabled``: lights set but off must
    cost nothing."""
    gl.glEnable(gl.GL_LIGHTING)
    for i in range(8):
        light = gl.GL_LIGHT0 + i
        angle = 2 * np.pi * i / 8
        (gl.glEnable if i < enabled else gl.glDisable)(light)
        gl.glLightfv(light, gl.GL_POSITION, (3 * np.cos(angle), 3 * np.sin(angle), 2.0, 1.0))
        gl.glLightfv(light, gl.GL_SPOT_DIRECTION, (-np.cos(angle), -np.sin(angle), -0.5))
        gl.glLightf(light, gl.GL_SPOT_CUTOFF, 40.0)
        gl.glLightf(light, gl.GL_SPOT_EXPONENT, 8.0)
        gl.glLightf(light, gl.GL_LINEAR_ATTENUATION, 0.1)
        gl.glLightf(light, gl.GL_QUADRATIC_ATTENUATION, 0.02)
        gl.glLightfv(light, gl.GL_DIFFUSE, (0.5, 0.4, 0.3, 1.0))
        gl.glLightfv(light, gl.GL_SPECULAR, (0.4, 0.4, 0.4, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 30.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glEnable(gl.GL_NORMALIZE)


def eight_spots(gl: GLModule) -> None:
    """(c) eight attenuated spot lights, local viewer, two-sided."""
    spot_lights(gl, 8)


SCENES: dict[str, Callable[[GLModule], None]] = {
    "a: directional diffuse": directional_diffuse,
    "b: lecture (local light, local viewer, shininess 50)": lecture,
    "c: 8 attenuated spots, local viewer, two-sided": eight_spots,
}
SPOTS_PREFIX = "spots:"  # "spots:K": scene (c) with its first K lights on (the light-count sweep)


def spots_name(enabled: int) -> str:
    return f"{SPOTS_PREFIX}{enabled}"


def scene_setup(name: str) -> Callable[[GLModule], None]:
    """The setup function of a scene of SCENES, or of ``spots_name(K)``."""
    if name.startswith(SPOTS_PREFIX):
        enabled = int(name[len(SPOTS_PREFIX):])
        return lambda gl: spot_lights(gl, enabled)
    return SCENES[name]


def geometry(count: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """``count`` float32 vertices in a unit cube around (0, 0, -3) and random normals."""
    rng = np.random.default_rng(seed)
    vertices = (rng.uniform(-1, 1, (count, 3)) + (0.0, 0.0, -3.0)).astype(np.float32)
    normals = rng.normal(size=(count, 3)).astype(np.float32)
    return vertices, normals
