"""Scenes that show fixedgl's lighting without a rasterizer: a sphere lit per pixel.

Each pixel of the image is one vertex of an analytic unit sphere (its point and normal), lit by
:func:`fixedgl.light` with the current GL state, so the picture is the lighting equation itself.
"""

from __future__ import annotations

from typing import Any

import numpy as np

import fixedgl
import fixedgl.GL as gl

SPHERE_CENTER = np.array([0.0, 0.0, -3.0])


def lecture_state(gl: Any = gl) -> None:
    """The course's example: light at (0, -10, 0, 1) with ambient .1, diffuse .9, specular 1; red
    material, white specular, shininess 50; local viewer on; one-sided. ``gl``: the GL module to
    set it on (fixedgl.GL, or PyOpenGL's for Mesa)."""
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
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
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_FALSE)


def sphere_pixels(size: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Points and normals of the visible unit sphere at SPHERE_CENTER, one per covered pixel,
    seen through a 50-degree perspective camera at the origin; and the covered-pixel mask."""
    half_width = np.tan(np.radians(25.0))
    coords = (np.arange(size) + 0.5) / size * 2 - 1
    x, y = np.meshgrid(coords * half_width, -coords * half_width)
    rays = np.stack([x, y, -np.ones_like(x)], axis=-1)
    rays /= np.linalg.norm(rays, axis=-1, keepdims=True)
    b = rays @ SPHERE_CENTER
    disc = b * b - (SPHERE_CENTER @ SPHERE_CENTER - 1.0)
    mask = disc > 0
    t = b[mask] - np.sqrt(disc[mask])
    points = rays[mask] * t[:, None]
    return points, points - SPHERE_CENTER, mask


def render_sphere(size: int = 256, precision: str = "float32") -> np.ndarray:
    """An RGB uint8 image of the sphere lit with the current state (black background)."""
    points, normals, mask = sphere_pixels(size)
    lit = fixedgl.light(points, normals, precision=precision)
    image = np.zeros((size, size, 3))
    image[mask] = lit.primary[:, :3] + lit.secondary[:, :3]
    return (np.clip(image, 0, 1) * 255 + 0.5).astype(np.uint8)
