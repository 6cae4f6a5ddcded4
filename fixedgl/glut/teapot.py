"""The teapot, teacup and teaspoon of freeglut 3.4's ``fg_teapot.c``.

Each object is a set of bicubic Bezier patches (:mod:`fixedgl.glut.teapot_data`) evaluated on a
fixed grid: 8 x 8 points per patch for the solids, 10 x 10 for the wireframes. As in freeglut:

* the control points are turned into GLUT's orientation and size first (``x``, ``z - offset``,
  ``-y``, each times ``scale / 2``), with ``scale`` the size argument (divided by 2.5 for the
  teacup and the teaspoon) and ``offset`` 1.575 (teapot), 1.5121 (teacup), -0.0315 (teaspoon);
* points and tangents are sums of Bernstein coefficients times control points, accumulated in
  float32 in freeglut's order; the normal is the cross product of the two tangents divided by
  its length; the first row of the lid's top patch and of the bottom patch gets (0, 1, 0) and
  (0, -1, 0) instead (the tangents vanish there);
* patches of the rim, body, lid and bottom are rotated into the other three quadrants and those
  of the handle and spout mirrored across the x-y plane (teapot; the teacup likewise);
* solids are one ``glDrawElements(GL_TRIANGLES)`` over two triangles per grid square, with
  texture coordinates (u, v) on the grid (``GL_TEXTURE_COORD_ARRAY`` is enabled for the draw and
  disabled after it); wireframes are ``glDrawElements(GL_LINE_STRIP)`` runs along the grid's
  columns of every patch, then along its rows.

freeglut caches each object's arrays between calls and computes the normals only on the first
call: a later call with a different size recomputes the vertices but keeps the first call's
normals. fixedgl keeps the same caches (per process), so a sequence of calls gives what it gives
with freeglut (the normals differ between sizes only by rounding, except that a first call with a
negative or zero size leaves flipped or undefined normals for every later call, as in freeglut).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fixedgl import constants as gl
from fixedgl.glut import teapot_data
from fixedgl.glut.shapes import draw_solid, draw_wire

F32 = np.float32
SOLID_SUBDIVISIONS = 8
WIRE_SUBDIVISIONS = 10


def bernstein(subdivisions: int) -> tuple[np.ndarray, np.ndarray]:
    """pregenBernstein: the cubic Bernstein polynomials and their derivatives at
    ``s / (subdivisions - 1)``, s = 0 .. subdivisions - 1: two (subdivisions, 4) float32 arrays."""
    x = np.arange(subdivisions, dtype=np.float32) / (F32(subdivisions) - F32(1))
    inv = F32(1) - x
    three, six = F32(3), F32(6)
    b0 = np.empty((subdivisions, 4), dtype=np.float32)
    b1 = np.empty((subdivisions, 4), dtype=np.float32)
    temp = inv * inv
    b0[:, 0], b1[:, 0] = inv * temp, F32(-3) * temp
    b0[:, 1], b1[:, 1] = three * x * temp, three * temp - six * x * inv
    temp = x * x
    b0[:, 2], b1[:, 2] = three * temp * inv, six * x * inv - three * temp
    b0[:, 3], b1[:, 3] = x * temp, three * temp
    return b0, b1


def evaluate_patch(cp: np.ndarray, b0: np.ndarray, b1: np.ndarray, with_normals: bool
                   ) -> tuple[np.ndarray, np.ndarray | None]:
    """evalBezierWithNorm / evalBezier for one patch: (n*n, 3) points, u the slow index, and
    (with ``with_normals``) the unit normals, all in freeglut's float32 order of operations."""
    n = len(b0)
    zero = np.zeros((n, n, 3), dtype=np.float32)
    points, tan1, tan2 = zero.copy(), zero.copy(), zero.copy()
    for i in range(4):
        row0 = np.zeros((n, 3), dtype=np.float32)   # vert_0 per v
        row1 = np.zeros((n, 3), dtype=np.float32)   # vert_1 per v
        for j in range(4):
            row0 = row0 + b0[:, j, None] * cp[i, j][None, :]
            row1 = row1 + b1[:, j, None] * cp[i, j][None, :]
        weight0 = b0[:, i, None, None]              # bern_0[u][i], broadcast over v and xyz
        points = points + weight0 * row0[None, :, :]
        if with_normals:
            tan1 = tan1 + weight0 * row1[None, :, :]
            tan2 = tan2 + b1[:, i, None, None] * row0[None, :, :]
    points = points.reshape(-1, 3)
    if not with_normals:
        return points, None
    t1, t2 = tan1.reshape(-1, 3), tan2.reshape(-1, 3)
    normals = np.stack([t1[:, 1] * t2[:, 2] - t1[:, 2] * t2[:, 1],
                        t1[:, 2] * t2[:, 0] - t1[:, 0] * t2[:, 2],
                        t1[:, 0] * t2[:, 1] - t1[:, 1] * t2[:, 0]], axis=1)
    length = np.sqrt(normals[:, 0] * normals[:, 0] + normals[:, 1] * normals[:, 1]
                     + normals[:, 2] * normals[:, 2])
    with np.errstate(divide="ignore", invalid="ignore"):
        normals = normals / length[:, None]
    return points, normals


def rotate_or_reflect(values: np.ndarray, copies: int, subdivisions: int) -> np.ndarray:
    """rotOrReflect: ``copies`` 4 adds the patch turned 90, 180 and 270 degrees about y; 2 adds it
    mirrored across the x-y plane with its rows in reverse order (to keep the winding)."""
    x, y, z = values[:, 0], values[:, 1], values[:, 2]
    if copies == 4:
        return np.concatenate([values, np.stack([z, y, -x], 1), np.stack([-x, y, -z], 1),
                               np.stack([-z, y, x], 1)])
    if copies == 2:
        rows = values.reshape(subdivisions, subdivisions, 3)[::-1].reshape(-1, 3)
        return np.concatenate([values, rows * np.float32([1, 1, -1])])
    return values


@dataclass(frozen=True)
class Teaset:
    """One object of the teaset: its patches, control points and how freeglut places them."""

    name: str
    patches: tuple[tuple[int, ...], ...]
    control_points: np.ndarray
    z_offset: np.float32
    rotate_and_flip: bool       # the first six patches get 4 copies, the others 2 (else 1)
    normal_fix: bool            # the teapot's lid top (patch 3) and bottom (patch 5)
    size_divisor: np.float32 | None

    def patch_count(self) -> int:
        if not self.rotate_and_flip:
            return len(self.patches)
        return sum(4 if p < 6 else 2 for p in range(len(self.patches)))


TEAPOT = Teaset("teapot", teapot_data.PATCHDATA_TEAPOT,
                np.array(teapot_data.CPDATA_TEAPOT, dtype=np.float32), F32(1.575), True, True, None)
TEACUP = Teaset("teacup", teapot_data.PATCHDATA_TEACUP,
                np.array(teapot_data.CPDATA_TEACUP, dtype=np.float32), F32(1.5121), True, False, F32(2.5))
TEASPOON = Teaset("teaspoon", teapot_data.PATCHDATA_TEASPOON,
                  np.array(teapot_data.CPDATA_TEASPOON, dtype=np.float32), F32(-0.0315), False, False,
                  F32(2.5))


@dataclass
class TeasetCache:
    """freeglut's per-object, per-style static arrays (vertices, normals, texcoords, indices)."""

    inited: bool = False
    last_scale: np.float32 = F32(0)
    vertices: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), np.float32))
    normals: np.ndarray = field(default_factory=lambda: np.zeros((0, 3), np.float32))
    texcoords: np.ndarray | None = None
    indices: np.ndarray = field(default_factory=lambda: np.zeros(0, np.uint16))


_CACHES: dict[tuple[str, bool], TeasetCache] = {}


def teaset_arrays(obj: Teaset, scale: np.float32, wire: bool) -> TeasetCache:
    """fghTeaset's array generation, with freeglut's caching (see the module docstring)."""
    cache = _CACHES.setdefault((obj.name, wire), TeasetCache())
    n = WIRE_SUBDIVISIONS if wire else SOLID_SUBDIVISIONS
    if cache.inited and scale == cache.last_scale:
        return cache
    b0, b1 = bernstein(n)
    first = not cache.inited
    half = F32(2)
    vertices, normals = [], []
    for p, patch in enumerate(obj.patches):
        copies = (4 if p < 6 else 2) if obj.rotate_and_flip else 1
        fix = (1 if p == 3 else 2 if p == 5 else 0) if obj.normal_fix else 0
        points = obj.control_points[list(patch)]
        cp = np.stack([points[:, 0] * scale / half, (points[:, 2] - obj.z_offset) * scale / half,
                       -points[:, 1] * scale / half], axis=1).reshape(4, 4, 3)
        patch_vertices, patch_normals = evaluate_patch(cp, b0, b1, with_normals=first)
        vertices.append(rotate_or_reflect(patch_vertices, copies, n))
        if patch_normals is not None:
            if fix:
                patch_normals[:n] = (0.0, 1.0 if fix == 1 else -1.0, 0.0)
            normals.append(rotate_or_reflect(patch_normals, copies, n))
    cache.vertices = np.concatenate(vertices).astype(np.float32)
    cache.last_scale = scale
    if first:
        cache.normals = np.concatenate(normals).astype(np.float32)
        patches = obj.patch_count()
        grid = np.arange(n * n).reshape(n, n)                    # [row r (u), column c (v)]
        starts = (np.arange(patches) * n * n)[:, None, None]
        if wire:
            columns = (starts + grid.T[None]).reshape(-1)         # for c: for r: r*n + c
            rows = (starts + grid[None]).reshape(-1)              # for r: for c: r*n + c
            cache.indices = (np.concatenate([columns, rows]) % 65536).astype(np.uint16)
        else:
            u = np.arange(n, dtype=np.float32) / (F32(n) - F32(1))
            texcoords = np.stack(np.meshgrid(u, u, indexing="ij"), axis=-1).reshape(-1, 2)
            cache.texcoords = np.tile(texcoords, (patches, 1)).astype(np.float32)
            row1 = (starts + grid[None, :-1, :-1]).reshape(-1)
            row2 = row1 + n
            triangles = np.stack([row1, row2, row2 + 1, row1, row2 + 1, row1 + 1], axis=1)
            cache.indices = (triangles.reshape(-1) % 65536).astype(np.uint16)
        cache.inited = True
    return cache


def draw_teaset(obj: Teaset, size: float, wire: bool) -> None:
    """fghTeaset: generate (or reuse) the arrays and draw them."""
    scale = F32(size) if obj.size_divisor is None else F32(size) / obj.size_divisor
    arrays = teaset_arrays(obj, scale, wire)
    n = WIRE_SUBDIVISIONS if wire else SOLID_SUBDIVISIONS
    if wire:
        draw_wire(arrays.vertices, arrays.normals, arrays.indices, obj.patch_count() * n * 2, n,
                  gl.GL_LINE_STRIP)
    else:
        draw_solid(arrays.vertices, arrays.normals, arrays.texcoords, arrays.indices, 1,
                   len(arrays.indices))


def reset_caches() -> None:
    """Forget the cached arrays (freeglut keeps them for the life of the process)."""
    _CACHES.clear()


def glutSolidTeapot(size: float) -> None:
    draw_teaset(TEAPOT, size, wire=False)


def glutWireTeapot(size: float) -> None:
    draw_teaset(TEAPOT, size, wire=True)


def glutSolidTeacup(size: float) -> None:
    draw_teaset(TEACUP, size, wire=False)


def glutWireTeacup(size: float) -> None:
    draw_teaset(TEACUP, size, wire=True)


def glutSolidTeaspoon(size: float) -> None:
    draw_teaset(TEASPOON, size, wire=False)


def glutWireTeaspoon(size: float) -> None:
    draw_teaset(TEASPOON, size, wire=True)


__all__ = [name for name in dir() if name.startswith("glut")]
