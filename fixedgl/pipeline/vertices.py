"""Per-vertex processing: lighting, eye, clip and window coordinates, texture coordinates,
and each vertex's clip outcode (which planes it is outside of)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fixedgl import constants as gl
from fixedgl.context import Context
from fixedgl.lighting import light_eye_space
from fixedgl.lighting.eye_space import eye_positions
from fixedgl.pipeline import reuse, texgen
from fixedgl.pipeline.batch import VertexBatch

# Column slices of an attribute row, the form clipping interpolates.
CLIP = slice(0, 4)
EYE = slice(4, 8)
FRONT = slice(8, 12)
FRONT_SECONDARY = slice(12, 16)
BACK = slice(16, 20)
BACK_SECONDARY = slice(20, 24)
COLORS = slice(8, 24)
TEXCOORD = slice(24, 28)
FOG = slice(28, 29)
ROW_WIDTH = 29
UNUSABLE = 1 << 30  # outcode bit of a vertex no primitive can use

# Each view-volume plane as coefficients of clip (x, y, z, w), inside where the dot is >= 0,
# in Mesa's clipping order: right, left, top, bottom, near, far; user planes follow.
VIEW_VOLUME = np.array([
    [-1.0, 0.0, 0.0, 1.0], [1.0, 0.0, 0.0, 1.0],
    [0.0, -1.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0],
    [0.0, 0.0, 1.0, 1.0], [0.0, 0.0, -1.0, 1.0],
])


@dataclass
class Vertices:
    """A processed batch. ``colors[:, 0..3]`` are front primary, front secondary, back primary,
    back secondary (the back ones equal the front ones unless two-sided lighting is on)."""

    clip: np.ndarray  # (N, 4) float64
    eye: np.ndarray  # (N, 4) float64
    window: np.ndarray  # (N, 4): window x, y, z and clip w
    colors: np.ndarray  # (N, 4, 4) float32
    texcoords: np.ndarray  # (N, 4)
    outcodes: np.ndarray  # (N,) bit p set: outside plane p
    fog: np.ndarray  # (N, 1) the fog coordinate (zeros with fog disabled)
    secondary_varies: bool = False  # per-vertex secondary colors (else one for the whole batch)

    def rows(self, index: np.ndarray) -> np.ndarray:
        """Attribute rows of the vertices ``index`` (any shape), for clipping."""
        parts = (self.clip[index], self.eye[index], self.colors[index].reshape(*np.shape(index), 16),
                 self.texcoords[index], self.fog[index])
        return np.concatenate(parts, axis=-1).astype(np.float64)


def plane_distances(clip: np.ndarray, eye: np.ndarray, user_planes: list[np.ndarray]) -> np.ndarray:
    """(..., P) signed distances to the view-volume planes and the user planes (inside >= 0)."""
    # clip @ VIEW_VOLUME.T, written out: the same sums (each plane has two unit coefficients),
    # and a BLAS product of this shape is two orders of magnitude slower than six subtractions.
    x, y, z, w = clip[..., 0], clip[..., 1], clip[..., 2], clip[..., 3]
    with np.errstate(invalid="ignore", over="ignore"):
        distances = [np.stack([w - x, x + w, w - y, y + w, z + w, w - z], axis=-1)]
    if user_planes:
        distances.append(eye @ np.array(user_planes).T)
    return np.concatenate(distances, axis=-1)


def window_coordinates(ctx: Context, clip: np.ndarray) -> np.ndarray:
    """Window x, y, z (glViewport, glDepthRange) and the clip w, of (..., 4) clip coordinates."""
    v = ctx.viewport
    w = clip[..., 3]
    window = np.empty(clip.shape)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # unusable vertices
        inverse_w = 1.0 / w
        window[..., 0] = (clip[..., 0] * inverse_w + 1.0) * (v.width / 2.0) + v.x
        window[..., 1] = (clip[..., 1] * inverse_w + 1.0) * (v.height / 2.0) + v.y
        window[..., 2] = clip[..., 2] * inverse_w * ((v.far - v.near) / 2.0) + (v.far + v.near) / 2.0
    window[..., 3] = w
    return window


def fog_coordinates(ctx: Context, batch: VertexBatch, eye: np.ndarray) -> np.ndarray:
    """(N, 1) each vertex's fog coordinate, as llvmpipe's fixed-function vertex shader computes
    it: |z_eye| for GL_FRAGMENT_DEPTH (Mesa's GL_EYE_PLANE_ABSOLUTE_NV), else the absolute value
    of the vertex's fog coordinate (glFogCoord, the fog coordinate array). A constant broadcast
    (no copy) when every vertex has the same; zeros with fog disabled."""
    count = len(batch)
    if not ctx.enabled[gl.GL_FOG]:
        return np.broadcast_to(np.zeros((1, 1)), (count, 1))
    if ctx.fog.coord_src == gl.GL_FRAGMENT_DEPTH:
        return np.abs(eye[:, 2:3])
    if batch.fog_coords is not None:
        return np.abs(batch.fog_coords).reshape(count, 1)
    return np.broadcast_to(np.full((1, 1), abs(ctx.current.fog_coord)), (count, 1))


def light_batch(ctx: Context, batch: VertexBatch, eye: np.ndarray, precision: str = "float32") -> np.ndarray:
    """(N, 4, 4) float32 lit colors of a batch whose eye positions are ``eye``: front primary,
    front secondary, back primary, back secondary (see :class:`Vertices`)."""
    count = len(batch)
    colors = np.empty((count, 4, 4), dtype=np.float32)
    runs = batch.material_runs or [(0, None, None)]
    bounds = [start for start, _, _ in runs] + [count]
    for (start, front, back), stop in zip(runs, bounds[1:]):
        part = slice(start, stop)
        materials = None if front is None else (front, back)
        lit = light_eye_space(ctx, eye[part], batch.normals[part], batch.colors[part],
                              precision=precision, materials=materials)
        colors[part, 0], colors[part, 1] = lit.primary, lit.secondary
        colors[part, 2] = lit.primary if lit.back_primary is None else lit.back_primary
        colors[part, 3] = lit.secondary if lit.back_secondary is None else lit.back_secondary
    if batch.secondary_colors is not None and not ctx.enabled[gl.GL_LIGHTING]:
        colors[:, 1] = colors[:, 3] = np.clip(batch.secondary_colors, 0.0, 1.0)  # per-vertex ones
    return colors


def process_vertices(ctx: Context, batch: VertexBatch, user_planes: list[np.ndarray],
                     precision: str = "float32") -> Vertices:
    count = len(batch)
    eye = eye_positions(ctx.modelview, batch.positions)
    with np.errstate(invalid="ignore", over="ignore"):  # NaN / Inf vertices become unusable below
        clip = eye @ ctx.projection.T
    texture_matrix = ctx.texture_stacks[0].top  # unit 0: the one the rasterizer samples
    texcoords = texgen.generate(ctx, batch.texcoords, batch.positions, eye, batch.normals)
    if not np.array_equal(texture_matrix, np.eye(4)):
        texcoords = texcoords @ texture_matrix.T
    # Static geometry drawn again with the same lighting state and modelview: its colors as before.
    colors = reuse.lit_colors(ctx, batch, precision, lambda: light_batch(ctx, batch, eye, precision))
    with np.errstate(invalid="ignore"):
        outside = plane_distances(clip, eye, user_planes) < 0
    outcodes = np.zeros(count, dtype=np.int32)
    for plane in range(outside.shape[1]):
        outcodes |= outside[:, plane].astype(np.int32) << plane
    # A vertex with a NaN or infinite coordinate, or at clip (0, 0, 0, 0), has no window position:
    # every primitive using it is dropped (as Mesa drops NaN vertices).
    unusable = ~np.all(np.isfinite(clip), axis=1) | ((outcodes == 0) & (clip[:, 3] == 0))
    outcodes[unusable] = UNUSABLE
    secondary_varies = batch.secondary_colors is not None and not ctx.enabled[gl.GL_LIGHTING]
    return Vertices(clip, eye, window_coordinates(ctx, clip), colors, texcoords, outcodes,
                    fog_coordinates(ctx, batch, eye), secondary_varies)
