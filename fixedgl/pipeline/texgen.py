"""Texture coordinate generation (GL 2.1 section 2.11.4) for unit 0, the unit the rasterizer
samples; the other units' generation is state only.

Each coordinate enabled by GL_TEXTURE_GEN_S/T/R/Q (of unit 0) replaces the vertex's own:
OBJECT_LINEAR and EYE_LINEAR are dot products with the object or (already transformed) eye plane;
SPHERE_MAP, REFLECTION_MAP and NORMAL_MAP come from the unit vector to the vertex in eye space
and the eye-space normal (normalized or rescaled as GL_NORMALIZE / GL_RESCALE_NORMAL say), as
Mesa's fixed-function vertex program computes them.
"""

from __future__ import annotations

import numpy as np

from fixedgl import constants as gl
from fixedgl.context import Context
from fixedgl.lighting.eye_space import eye_normals, safe_normalize

GEN_CAPABILITIES = (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_R, gl.GL_TEXTURE_GEN_Q)
NEEDS_NORMALS = frozenset({gl.GL_SPHERE_MAP, gl.GL_REFLECTION_MAP, gl.GL_NORMAL_MAP})


def generating(ctx: Context) -> tuple[int, ...]:
    """The coordinates (0..3) unit 0 generates."""
    return tuple(i for i, cap in enumerate(GEN_CAPABILITIES) if ctx.enabled[(0, cap)])


def generate(ctx: Context, texcoords: np.ndarray, positions: np.ndarray, eye: np.ndarray,
             normals: np.ndarray) -> np.ndarray:
    """(N, 4) texture coordinates with unit 0's generated coordinates in place of the given ones."""
    coords = generating(ctx)
    if not coords:
        return texcoords
    texgen = ctx.texture_units[0].texgen
    modes = {texgen[i].mode for i in coords}
    out = np.array(texcoords, dtype=np.float64, copy=True)
    normal = reflection = None
    with np.errstate(invalid="ignore", over="ignore"):
        if modes & NEEDS_NORMALS:
            normal = eye_normals(ctx.modelview, normals, ctx.enabled[gl.GL_NORMALIZE],
                                 ctx.enabled[gl.GL_RESCALE_NORMAL])
            u = safe_normalize(eye[:, :3])
            reflection = u - 2.0 * normal * np.sum(normal * u, axis=1, keepdims=True)
        for i in coords:
            mode = texgen[i].mode
            if mode == gl.GL_OBJECT_LINEAR:
                out[:, i] = positions @ np.asarray(texgen[i].object_plane)
            elif mode == gl.GL_EYE_LINEAR:
                out[:, i] = eye @ np.asarray(texgen[i].eye_plane)
            elif mode == gl.GL_SPHERE_MAP:
                assert reflection is not None
                rx, ry, rz = reflection.T
                m = 2.0 * np.sqrt(rx * rx + ry * ry + (rz + 1.0) ** 2)
                out[:, i] = reflection[:, i] / m + 0.5
            elif mode == gl.GL_REFLECTION_MAP:
                assert reflection is not None
                out[:, i] = reflection[:, i]
            else:  # GL_NORMAL_MAP
                assert normal is not None
                out[:, i] = normal[:, i]
    return out
