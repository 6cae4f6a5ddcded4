"""The GLUT shapes of freeglut 3.4's ``fg_geometry.c``, generated and drawn as freeglut does.

Every shape is built with freeglut's arithmetic, which is float32 (``GLfloat``) throughout: the
circle tables take ``sin``/``cos`` in double of a float32 angle and round them to float32, and
every product and sum after that is a float32 operation in the same order as freeglut's C code
(numpy float32 operations round each result exactly as C's float arithmetic does on x86-64).
The vertex and normal arrays, the index arrays (``GLushort``, so indices wrap past 65535 as
freeglut's do), the primitive types and the draw calls are freeglut's, through the GL 1.1 path
freeglut takes in a compatibility context:

* solids: ``glEnableClientState(GL_VERTEX_ARRAY)``, ``(GL_NORMAL_ARRAY)``, ``glVertexPointer``,
  ``glNormalPointer``, then ``glDrawArrays(GL_TRIANGLES)`` (triangle-faced polyhedra, the sponge),
  one ``glDrawElements(GL_TRIANGLES)`` (cube, dodecahedron, rhombic dodecahedron, split into
  triangles) or one ``glDrawElements(GL_TRIANGLE_STRIP)`` per strip (sphere, cone, cylinder,
  torus), and both arrays disabled again;
* wireframes: the same arrays, one ``glDrawArrays(GL_LINE_LOOP)`` per face (polyhedra) or
  ``glDrawElements`` of GL_LINE_STRIP / GL_LINES / GL_LINE_LOOP index runs, then the second set of
  GL_LINE_LOOPs (sphere, cone, cylinder, torus).

freeglut does not restore the client state: both arrays are *disabled* after every shape, and the
array pointers are left pointing at the shape's arrays. fixedgl does the same. With
``glutSetOption(GLUT_GEOMETRY_VISUALIZE_NORMALS, 1)`` on the current window, solids also draw each
normal as a line a quarter long in the inverse of the current color, as freeglut does.

Differences from freeglut: arguments for which freeglut's C code allocates a negative size (a
negative slice count) draw nothing here instead of failing; the GL 2.0 path (used when a program
sets freeglut's vertex attribute locations for shaders) is not taken, since fixedgl has no
shaders: :func:`glutSetVertexAttribCoord3` & co. are accepted and ignored.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from fixedgl import constants as gl
from fixedgl.glut import target

F32 = np.float32


def _f(value: float) -> np.float32:
    """A double rounded to float32, as C's ``(GLfloat)`` cast does."""
    return np.float32(value)


def _float_array(values: Sequence[float], width: int = 3) -> np.ndarray:
    return np.array(values, dtype=np.float32).reshape(-1, width)


# --- drawing: fghDrawGeometrySolid / fghDrawGeometryWire (the GL 1.1 path) ----------------------

def _visualize_normals() -> bool:
    from fixedgl.glut import session

    current = session.current_window_or_none()
    return current is not None and current.visualize_normals


def draw_solid(vertices: np.ndarray, normals: np.ndarray, texcoords: np.ndarray | None,
               indices: np.ndarray | None, parts: int, per_part: int) -> None:
    """freeglut's ``fghDrawGeometrySolid``: GL_TRIANGLES without indices, else GL_TRIANGLES
    (``parts == 1``) or ``parts`` GL_TRIANGLE_STRIPs of ``per_part`` indices each."""
    gl_ = target()
    count = len(vertices)
    lines = _normal_lines(vertices, normals) if _visualize_normals() else None
    gl_.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl_.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl_.glVertexPointer(3, gl.GL_FLOAT, 0, vertices)
    gl_.glNormalPointer(gl.GL_FLOAT, 0, normals)
    if texcoords is not None:
        gl_.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl_.glTexCoordPointer(2, gl.GL_FLOAT, 0, texcoords)
    if indices is None:
        gl_.glDrawArrays(gl.GL_TRIANGLES, 0, count)
    elif parts > 1:
        for i in range(parts):
            gl_.glDrawElements(gl.GL_TRIANGLE_STRIP, per_part, gl.GL_UNSIGNED_SHORT,
                               indices[i * per_part:(i + 1) * per_part])
    else:
        gl_.glDrawElements(gl.GL_TRIANGLES, per_part, gl.GL_UNSIGNED_SHORT, indices)
    gl_.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl_.glDisableClientState(gl.GL_NORMAL_ARRAY)
    if texcoords is not None:
        gl_.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    if lines is not None:
        _draw_normal_lines(lines)


def draw_wire(vertices: np.ndarray, normals: np.ndarray, indices: np.ndarray | None, parts: int,
              per_part: int, mode: int, indices2: np.ndarray | None = None, parts2: int = 0,
              per_part2: int = 0) -> None:
    """freeglut's ``fghDrawGeometryWire``: ``parts`` runs of ``per_part`` vertices in ``mode``
    (consecutive vertices without indices), then ``parts2`` GL_LINE_LOOPs of ``indices2``."""
    gl_ = target()
    gl_.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl_.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl_.glVertexPointer(3, gl.GL_FLOAT, 0, vertices)
    gl_.glNormalPointer(gl.GL_FLOAT, 0, normals)
    if indices is None:
        for i in range(parts):
            gl_.glDrawArrays(mode, i * per_part, per_part)
    else:
        for i in range(parts):
            gl_.glDrawElements(mode, per_part, gl.GL_UNSIGNED_SHORT,
                               indices[i * per_part:(i + 1) * per_part])
    if indices2 is not None:
        for i in range(parts2):
            gl_.glDrawElements(gl.GL_LINE_LOOP, per_part2, gl.GL_UNSIGNED_SHORT,
                               indices2[i * per_part2:(i + 1) * per_part2])
    gl_.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl_.glDisableClientState(gl.GL_NORMAL_ARRAY)


def _normal_lines(vertices: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """fghGenerateNormalVisualization: per vertex, the vertex and the vertex plus normal / 4."""
    lines = np.empty((2 * len(vertices), 3), dtype=np.float32)
    lines[0::2] = vertices
    lines[1::2] = vertices + normals / F32(4)
    return lines


def _draw_normal_lines(lines: np.ndarray) -> None:
    """fghDrawNormalVisualization11: the lines in (1,1,1) minus the current color."""
    gl_ = target()
    color = np.asarray(gl_.glGetFloatv(gl.GL_CURRENT_COLOR), dtype=np.float32).reshape(-1)
    one = F32(1)
    gl_.glColor4f(float(one - color[0]), float(one - color[1]), float(one - color[2]), float(color[3]))
    gl_.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl_.glVertexPointer(3, gl.GL_FLOAT, 0, lines)
    gl_.glDrawArrays(gl.GL_LINES, 0, len(lines))
    gl_.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl_.glColor4f(*(float(c) for c in color[:4]))


def _ushort(indices: Sequence[int] | np.ndarray) -> np.ndarray:
    """Indices as freeglut stores them: GLushort, wrapping modulo 65536."""
    return (np.asarray(indices, dtype=np.int64) % 65536).astype(np.uint16)


# --- polyhedra ---------------------------------------------------------------------------------

@dataclass(frozen=True)
class Polyhedron:
    """One of freeglut's polyhedra: vertex table, one normal per face, faces as vertex indices."""

    name: str
    vertices: np.ndarray        # (V, 3) float32
    face_normals: np.ndarray    # (F, 3) float32
    faces: np.ndarray           # (F, E) vertex indices

    @property
    def edges_per_face(self) -> int:
        return self.faces.shape[1]


# freeglut's decompositions of a quad and a pentagon into triangles (vert4Decomp, vert5Decomp).
DECOMPOSITION = {3: None, 4: (0, 1, 2, 0, 2, 3), 5: (0, 1, 2, 0, 2, 4, 4, 2, 3)}


def polyhedron_arrays(shape: Polyhedron) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """fghGenerateGeometryWithIndexArray: one vertex per face corner, the face's normal on each,
    and for quads and pentagons the triangle indices (None for triangle faces)."""
    faces, edges = shape.faces, shape.edges_per_face
    vertices = shape.vertices[faces.reshape(-1)]
    normals = np.repeat(shape.face_normals, edges, axis=0)
    samples = DECOMPOSITION[edges]
    if samples is None:
        return vertices, normals, None
    first = np.arange(len(faces))[:, None] * edges
    return vertices, normals, _ushort((first + np.asarray(samples)[None, :]).reshape(-1))


def draw_polyhedron(shape: Polyhedron, wire: bool, vertices: np.ndarray | None = None) -> None:
    """freeglut's fghDodecahedron & co.: the face-corner arrays, solid or one loop per face."""
    own_vertices, normals, indices = polyhedron_arrays(shape)
    vertices = own_vertices if vertices is None else vertices
    faces, edges = len(shape.faces), shape.edges_per_face
    if wire:
        draw_wire(vertices, normals, None, faces, edges, gl.GL_LINE_LOOP)
    else:
        draw_solid(vertices, normals, None, indices, 1, len(indices) if indices is not None else 0)


CUBE = Polyhedron(
    "cube",
    _float_array([.5, .5, .5, -.5, .5, .5, -.5, -.5, .5, .5, -.5, .5,
                  .5, -.5, -.5, .5, .5, -.5, -.5, .5, -.5, -.5, -.5, -.5]),
    _float_array([0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0,
                  -1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0]),
    np.array([0, 1, 2, 3, 0, 3, 4, 5, 0, 5, 6, 1, 1, 6, 7, 2, 7, 4, 3, 2, 4, 7, 6, 5]).reshape(6, 4),
)

_G, _H = 0.61803398875, 1.61803398875  # (sqrt(5) - 1) / 2 and (sqrt(5) + 1) / 2, as freeglut writes them
DODECAHEDRON = Polyhedron(
    "dodecahedron",
    _float_array([0.0, _H, _G, -1.0, 1.0, 1.0, -_G, 0.0, _H, _G, 0.0, _H, 1.0, 1.0, 1.0,
                  0.0, _H, -_G, 1.0, 1.0, -1.0, _G, 0.0, -_H, -_G, 0.0, -_H, -1.0, 1.0, -1.0,
                  0.0, -_H, _G, 1.0, -1.0, 1.0, -1.0, -1.0, 1.0, 0.0, -_H, -_G, -1.0, -1.0, -1.0,
                  1.0, -1.0, -1.0, _H, -_G, 0.0, _H, _G, 0.0, -_H, _G, 0.0, -_H, -_G, 0.0]),
    _float_array([0.0, 0.525731112119, 0.850650808354, 0.0, 0.525731112119, -0.850650808354,
                  0.0, -0.525731112119, 0.850650808354, 0.0, -0.525731112119, -0.850650808354,
                  0.850650808354, 0.0, 0.525731112119, -0.850650808354, 0.0, 0.525731112119,
                  0.850650808354, 0.0, -0.525731112119, -0.850650808354, 0.0, -0.525731112119,
                  0.525731112119, 0.850650808354, 0.0, 0.525731112119, -0.850650808354, 0.0,
                  -0.525731112119, 0.850650808354, 0.0, -0.525731112119, -0.850650808354, 0.0]),
    np.array([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 3, 2, 12, 13, 14, 8, 7, 15,
              3, 11, 16, 17, 4, 2, 1, 18, 19, 12, 7, 6, 17, 16, 15, 8, 14, 19, 18, 9,
              17, 6, 5, 0, 4, 16, 11, 10, 13, 15, 18, 1, 0, 5, 9, 19, 14, 13, 10, 12]).reshape(12, 5),
)

ICOSAHEDRON = Polyhedron(
    "icosahedron",
    _float_array([1.0, 0.0, 0.0,
                  0.447213595500, 0.894427191000, 0.0,
                  0.447213595500, 0.276393202252, 0.850650808354,
                  0.447213595500, -0.723606797748, 0.525731112119,
                  0.447213595500, -0.723606797748, -0.525731112119,
                  0.447213595500, 0.276393202252, -0.850650808354,
                  -0.447213595500, -0.894427191000, 0.0,
                  -0.447213595500, -0.276393202252, 0.850650808354,
                  -0.447213595500, 0.723606797748, 0.525731112119,
                  -0.447213595500, 0.723606797748, -0.525731112119,
                  -0.447213595500, -0.276393202252, -0.850650808354,
                  -1.0, 0.0, 0.0]),
    _float_array([0.760845213037948, 0.470228201835026, 0.341640786498800,
                  0.760845213036861, -0.179611190632978, 0.552786404500000,
                  0.760845213033849, -0.581234022404097, 0.0,
                  0.760845213036861, -0.179611190632978, -0.552786404500000,
                  0.760845213037948, 0.470228201835026, -0.341640786498800,
                  0.179611190628666, 0.760845213037948, 0.552786404498399,
                  0.179611190634277, -0.290617011204044, 0.894427191000000,
                  0.179611190633958, -0.940456403667806, 0.0,
                  0.179611190634278, -0.290617011204044, -0.894427191000000,
                  0.179611190628666, 0.760845213037948, -0.552786404498399,
                  -0.179611190633958, 0.940456403667806, 0.0,
                  -0.179611190634277, 0.290617011204044, 0.894427191000000,
                  -0.179611190628666, -0.760845213037948, 0.552786404498399,
                  -0.179611190628666, -0.760845213037948, -0.552786404498399,
                  -0.179611190634277, 0.290617011204044, -0.894427191000000,
                  -0.760845213036861, 0.179611190632978, -0.552786404500000,
                  -0.760845213033849, 0.581234022404097, 0.0,
                  -0.760845213036861, 0.179611190632978, 0.552786404500000,
                  -0.760845213037948, -0.470228201835026, 0.341640786498800,
                  -0.760845213037948, -0.470228201835026, -0.341640786498800]),
    np.array([0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 1, 1, 8, 2, 2, 7, 3, 3, 6, 4, 4, 10, 5,
              5, 9, 1, 1, 9, 8, 2, 8, 7, 3, 7, 6, 4, 6, 10, 5, 10, 9, 11, 9, 10, 11, 8, 9,
              11, 7, 8, 11, 6, 7, 11, 10, 6]).reshape(20, 3),
)

_R3 = 0.577350269189  # sqrt(1/3)
OCTAHEDRON = Polyhedron(
    "octahedron",
    _float_array([1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1]),
    _float_array([_R3, _R3, _R3, _R3, _R3, -_R3, _R3, -_R3, _R3, _R3, -_R3, -_R3,
                  -_R3, _R3, _R3, -_R3, _R3, -_R3, -_R3, -_R3, _R3, -_R3, -_R3, -_R3]),
    np.array([0, 1, 2, 0, 5, 1, 0, 2, 4, 0, 4, 5, 3, 2, 1, 3, 1, 5, 3, 4, 2, 3, 5, 4]).reshape(8, 3),
)

_S2, _Q = 0.707106781187, 0.353553390594  # sqrt(1/2), sqrt(1/8)
RHOMBIC_DODECAHEDRON = Polyhedron(
    "rhombic dodecahedron",
    _float_array([0.0, 0.0, 1.0, _S2, 0.0, 0.5, 0.0, _S2, 0.5, -_S2, 0.0, 0.5, 0.0, -_S2, 0.5,
                  _S2, _S2, 0.0, -_S2, _S2, 0.0, -_S2, -_S2, 0.0, _S2, -_S2, 0.0,
                  _S2, 0.0, -0.5, 0.0, _S2, -0.5, -_S2, 0.0, -0.5, 0.0, -_S2, -0.5, 0.0, 0.0, -1.0]),
    _float_array([_Q, _Q, 0.5, -_Q, _Q, 0.5, -_Q, -_Q, 0.5, _Q, -_Q, 0.5,
                  0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 0.0,
                  _Q, _Q, -0.5, -_Q, _Q, -0.5, -_Q, -_Q, -0.5, _Q, -_Q, -0.5]),
    np.array([0, 1, 5, 2, 0, 2, 6, 3, 0, 3, 7, 4, 0, 4, 8, 1, 5, 10, 6, 2, 6, 11, 7, 3,
              7, 12, 8, 4, 8, 9, 5, 1, 5, 9, 13, 10, 6, 10, 13, 11, 7, 11, 13, 12,
              8, 12, 13, 9]).reshape(12, 4),
)

_T1, _T2, _T3, _T4 = 0.333333333333, 0.942809041582, 0.471404520791, 0.816496580928
TETRAHEDRON = Polyhedron(
    "tetrahedron",
    _float_array([1.0, 0.0, 0.0, -_T1, _T2, 0.0, -_T1, -_T3, _T4, -_T1, -_T3, -_T4]),
    _float_array([-1.0, 0.0, 0.0, _T1, -_T2, 0.0, _T1, _T3, -_T4, _T1, _T3, _T4]),
    np.array([1, 3, 2, 0, 2, 3, 0, 3, 1, 0, 1, 2]).reshape(4, 3),
)


def cube_vertices(size: float) -> np.ndarray:
    """fghCube: the cube's face-corner vertices, times ``(GLfloat)size`` unless it is 1."""
    vertices, _, _ = polyhedron_arrays(CUBE)
    scale = _f(size)
    return vertices if scale == F32(1) else vertices * scale


def sierpinski_sponge_arrays(levels: int, offset: Sequence[float], scale: float
                             ) -> tuple[np.ndarray, np.ndarray]:
    """fghSierpinskiSpongeGenerate: 4**levels tetrahedra; offsets in double, vertices float32."""
    tetra_vertices, tetra_normals, _ = polyhedron_arrays(TETRAHEDRON)
    blocks: list[np.ndarray] = []

    def generate(level: int, at: tuple[float, float, float], size: np.float32) -> None:
        if level == 0:
            blocks.append(np.asarray(at, dtype=np.float64).astype(np.float32) + size * tetra_vertices)
            return
        size = _f(float(size) / 2.0)
        for i in range(4):
            corner = TETRAHEDRON.vertices[i]
            generate(level - 1, tuple(at[k] + float(size * corner[k]) for k in range(3)), size)

    if levels < 0:
        return np.zeros((0, 3), np.float32), np.zeros((0, 3), np.float32)
    generate(levels, tuple(float(v) for v in offset[:3]), _f(scale))
    vertices = np.concatenate(blocks).astype(np.float32)
    normals = np.tile(tetra_normals, (len(blocks), 1))
    return vertices, normals


# --- shapes with circular cross-sections -------------------------------------------------------

def circle_table(n: int, half: bool) -> tuple[np.ndarray, np.ndarray]:
    """fghCircleTable: sin and cos of ``|n| + 1`` angles around the circle (the half circle if
    ``half``); a negative ``n`` runs the other way. The last entry closes the loop."""
    size = abs(n)
    angle = F32(1 if half else 2) * F32(math.pi) / F32(n if n != 0 else 1)
    sines = np.empty(size + 1, dtype=np.float32)
    cosines = np.empty(size + 1, dtype=np.float32)
    sines[0], cosines[0] = 0.0, 1.0
    for i in range(1, size):
        a = float(angle * F32(i))
        sines[i], cosines[i] = math.sin(a), math.cos(a)
    if half:
        sines[size], cosines[size] = 0.0, -1.0
    else:
        sines[size], cosines[size] = sines[0], cosines[0]
    return sines, cosines


def sphere_arrays(radius: float, slices: int, stacks: int) -> tuple[np.ndarray, np.ndarray] | None:
    """fghGenerateSphere: the top, ``stacks - 1`` rings of ``slices``, the bottom."""
    if slices <= 0 or stacks < 2:
        return None
    r = _f(radius)
    sin1, cos1 = circle_table(-slices, False)
    sin2, cos2 = circle_table(stacks, True)
    x = np.multiply.outer(sin2[1:stacks], cos1[:slices])   # cost1[j] * sint2[i]
    y = np.multiply.outer(sin2[1:stacks], sin1[:slices])
    z = np.repeat(cos2[1:stacks], slices)
    ring_normals = np.stack([x.reshape(-1), y.reshape(-1), z], axis=1)
    normals = np.concatenate([[[0, 0, 1]], ring_normals, [[0, 0, -1]]]).astype(np.float32)
    vertices = np.concatenate([[[0, 0, r]], ring_normals * r, [[0, 0, -r]]]).astype(np.float32)
    return vertices, normals


def draw_sphere(radius: float, slices: int, stacks: int, wire: bool) -> None:
    """fghSphere."""
    arrays = sphere_arrays(radius, slices, stacks)
    if arrays is None:
        return
    vertices, normals = arrays
    last = len(vertices) - 1
    if wire:
        stack_idx = 1 + np.arange(stacks - 1)[:, None] * slices + np.arange(slices)[None, :]
        slice_idx = np.empty((slices, stacks + 1), dtype=np.int64)
        slice_idx[:, 0] = 0
        slice_idx[:, 1:stacks] = 1 + np.arange(slices)[:, None] + np.arange(stacks - 1)[None, :] * slices
        slice_idx[:, stacks] = last
        draw_wire(vertices, normals, _ushort(slice_idx.reshape(-1)), slices, stacks + 1, gl.GL_LINE_STRIP,
                  _ushort(stack_idx.reshape(-1)), stacks - 1, slices)
        return
    strips = []
    ring = np.arange(slices)
    strips.append(_strip(ring + 1, np.zeros(slices, np.int64), 1, 0))
    for i in range(stacks - 2):
        offset = 1 + i * slices
        strips.append(_strip(offset + ring + slices, offset + ring, offset + slices, offset))
    offset = 1 + (stacks - 2) * slices
    strips.append(_strip(np.full(slices, last), offset + ring, last, offset))
    draw_solid(vertices, normals, None, _ushort(np.concatenate(strips)), stacks, (slices + 1) * 2)


def _strip(first: np.ndarray, second: np.ndarray, close_first: int, close_second: int) -> np.ndarray:
    """One strip: pairs (first[j], second[j]), then the closing pair."""
    pairs = np.stack([np.asarray(first, np.int64), np.asarray(second, np.int64)], axis=1).reshape(-1)
    return np.concatenate([pairs, [close_first, close_second]])


def cone_arrays(base: float, height: float, slices: int, stacks: int
                ) -> tuple[np.ndarray, np.ndarray] | None:
    """fghGenerateCone: the base center, the base ring (normals down), ``stacks + 1`` side rings."""
    if slices <= 0 or stacks < 1:
        return None
    b, h = _f(base), _f(height)
    z, r = F32(0), b
    z_step = h / F32(stacks)
    r_step = b / F32(stacks)
    length = math.sqrt(float(h * h + b * b))
    cos_n, sin_n = _f(float(h) / length), _f(float(b) / length)
    sines, cosines = circle_table(-slices, False)
    sin_s, cos_s = sines[:slices], cosines[:slices]
    vertices = [np.array([[0, 0, z]], np.float32), np.stack([cos_s * r, sin_s * r, np.full(slices, z)], 1)]
    normals = [np.array([[0, 0, -1]], np.float32), np.tile(np.float32([0, 0, -1]), (slices, 1))]
    side_normals = np.stack([cos_s * cos_n, sin_s * cos_n, np.full(slices, sin_n, np.float32)], 1)
    for _ in range(stacks + 1):
        vertices.append(np.stack([cos_s * r, sin_s * r, np.full(slices, z, np.float32)], 1))
        normals.append(side_normals)
        z = z + z_step
        r = r - r_step
    return np.concatenate(vertices).astype(np.float32), np.concatenate(normals).astype(np.float32)


def draw_cone(base: float, height: float, slices: int, stacks: int, wire: bool) -> None:
    """fghCone."""
    arrays = cone_arrays(base, height, slices, stacks)
    if arrays is None:
        return
    vertices, normals = arrays
    ring = np.arange(slices)
    if wire:
        stack_idx = 1 + (np.arange(stacks)[:, None] + 1) * slices + ring[None, :]
        slice_idx = np.stack([1 + ring + slices, 1 + ring + (stacks + 1) * slices], axis=1)
        draw_wire(vertices, normals, _ushort(slice_idx.reshape(-1)), 1, slices * 2, gl.GL_LINES,
                  _ushort(stack_idx.reshape(-1)), stacks, slices)
        return
    strips = [_strip(np.zeros(slices, np.int64), ring + 1, 0, 1)]
    for i in range(stacks):
        offset = 1 + (i + 1) * slices
        strips.append(_strip(offset + ring, offset + ring + slices, offset, offset + slices))
    draw_solid(vertices, normals, None, _ushort(np.concatenate(strips)), stacks + 1, (slices + 1) * 2)


def cylinder_arrays(radius: float, height: float, slices: int, stacks: int
                    ) -> tuple[np.ndarray, np.ndarray] | None:
    """fghGenerateCylinder: bottom center and ring (normals down), ``stacks + 1`` side rings, top
    ring and center (normals up)."""
    if slices <= 0 or stacks < 1:
        return None
    rad, h = _f(radius), _f(height)
    z_step = h / F32(stacks)
    sines, cosines = circle_table(-slices, False)
    sin_s, cos_s = sines[:slices], cosines[:slices]
    z = F32(0)
    down, up = np.tile(np.float32([0, 0, -1]), (slices, 1)), np.tile(np.float32([0, 0, 1]), (slices, 1))

    def ring_at(height_z: np.float32) -> np.ndarray:
        return np.stack([cos_s * rad, sin_s * rad, np.full(slices, height_z, np.float32)], 1)

    vertices = [np.zeros((1, 3), np.float32), ring_at(z)]
    normals = [np.float32([[0, 0, -1]]), down]
    side = np.stack([cos_s, sin_s, np.zeros(slices, np.float32)], 1)
    for _ in range(stacks + 1):
        vertices.append(ring_at(z))
        normals.append(side)
        z = z + z_step
    z = z - z_step
    vertices += [ring_at(z), np.float32([[0, 0, h]])]
    normals += [up, np.float32([[0, 0, 1]])]
    return np.concatenate(vertices).astype(np.float32), np.concatenate(normals).astype(np.float32)


def draw_cylinder(radius: float, height: float, slices: int, stacks: int, wire: bool) -> None:
    """fghCylinder."""
    arrays = cylinder_arrays(radius, height, slices, stacks)
    if arrays is None:
        return
    vertices, normals = arrays
    last = len(vertices) - 1
    ring = np.arange(slices)
    if wire:
        stack_idx = 1 + (np.arange(stacks + 1)[:, None] + 1) * slices + ring[None, :]
        slice_idx = np.stack([1 + ring + slices, 1 + ring + (stacks + 1) * slices], axis=1)
        draw_wire(vertices, normals, _ushort(slice_idx.reshape(-1)), 1, slices * 2, gl.GL_LINES,
                  _ushort(stack_idx.reshape(-1)), stacks + 1, slices)
        return
    strips = [_strip(np.zeros(slices, np.int64), ring + 1, 0, 1)]
    for i in range(stacks):
        offset = 1 + (i + 1) * slices
        strips.append(_strip(offset + ring, offset + ring + slices, offset, offset + slices))
    offset = 1 + (stacks + 2) * slices
    strips.append(_strip(offset + ring, np.full(slices, last), offset, last))
    draw_solid(vertices, normals, None, _ushort(np.concatenate(strips)), stacks + 2, (slices + 1) * 2)


def torus_arrays(inner: float, outer: float, sides: int, rings: int
                 ) -> tuple[np.ndarray, np.ndarray] | None:
    """fghGenerateTorus: ``rings`` circles of ``sides`` vertices."""
    if sides < 2 or rings < 2:
        return None
    r_in, r_out = _f(inner), _f(outer)
    sin_psi, cos_psi = circle_table(rings, False)
    sin_phi, cos_phi = circle_table(-sides, False)
    sin_psi, cos_psi = sin_psi[:rings, None], cos_psi[:rings, None]
    sin_phi, cos_phi = sin_phi[None, :sides], cos_phi[None, :sides]
    reach = r_out + cos_phi * r_in                       # oradius + cphi[i] * iradius
    vertices = np.stack(np.broadcast_arrays(cos_psi * reach, sin_psi * reach, sin_phi * r_in), axis=-1)
    normals = np.stack(np.broadcast_arrays(cos_psi * cos_phi, sin_psi * cos_phi, sin_phi), axis=-1)
    return (vertices.reshape(-1, 3).astype(np.float32), normals.reshape(-1, 3).astype(np.float32))


def draw_torus(inner: float, outer: float, sides: int, rings: int, wire: bool) -> None:
    """fghTorus."""
    arrays = torus_arrays(inner, outer, sides, rings)
    if arrays is None:
        return
    vertices, normals = arrays
    grid = np.arange(rings)[:, None] * sides + np.arange(sides)[None, :]   # [ring j, side i]
    if wire:
        draw_wire(vertices, normals, _ushort(grid.reshape(-1)), rings, sides, gl.GL_LINE_LOOP,
                  _ushort(grid.T.reshape(-1)), sides, rings)
        return
    strips = []
    for i in range(sides):
        step = 1 if i != sides - 1 else -i
        column = grid[:, i]
        strips.append(_strip(column, column + step, i, i + step))
    draw_solid(vertices, normals, None, _ushort(np.concatenate(strips)), sides, (rings + 1) * 2)


# --- the GLUT entry points ---------------------------------------------------------------------

def glutSolidSphere(radius: float, slices: int, stacks: int) -> None:
    draw_sphere(radius, int(slices), int(stacks), wire=False)


def glutWireSphere(radius: float, slices: int, stacks: int) -> None:
    draw_sphere(radius, int(slices), int(stacks), wire=True)


def glutSolidCone(base: float, height: float, slices: int, stacks: int) -> None:
    draw_cone(base, height, int(slices), int(stacks), wire=False)


def glutWireCone(base: float, height: float, slices: int, stacks: int) -> None:
    draw_cone(base, height, int(slices), int(stacks), wire=True)


def glutSolidCylinder(radius: float, height: float, slices: int, stacks: int) -> None:
    draw_cylinder(radius, height, int(slices), int(stacks), wire=False)


def glutWireCylinder(radius: float, height: float, slices: int, stacks: int) -> None:
    draw_cylinder(radius, height, int(slices), int(stacks), wire=True)


def glutSolidTorus(innerRadius: float, outerRadius: float, nsides: int, rings: int) -> None:
    draw_torus(innerRadius, outerRadius, int(nsides), int(rings), wire=False)


def glutWireTorus(innerRadius: float, outerRadius: float, nsides: int, rings: int) -> None:
    draw_torus(innerRadius, outerRadius, int(nsides), int(rings), wire=True)


def glutSolidCube(size: float) -> None:
    draw_polyhedron(CUBE, False, cube_vertices(size))


def glutWireCube(size: float) -> None:
    draw_polyhedron(CUBE, True, cube_vertices(size))


def glutSolidTetrahedron() -> None:
    draw_polyhedron(TETRAHEDRON, False)


def glutWireTetrahedron() -> None:
    draw_polyhedron(TETRAHEDRON, True)


def glutSolidOctahedron() -> None:
    draw_polyhedron(OCTAHEDRON, False)


def glutWireOctahedron() -> None:
    draw_polyhedron(OCTAHEDRON, True)


def glutSolidDodecahedron() -> None:
    draw_polyhedron(DODECAHEDRON, False)


def glutWireDodecahedron() -> None:
    draw_polyhedron(DODECAHEDRON, True)


def glutSolidIcosahedron() -> None:
    draw_polyhedron(ICOSAHEDRON, False)


def glutWireIcosahedron() -> None:
    draw_polyhedron(ICOSAHEDRON, True)


def glutSolidRhombicDodecahedron() -> None:
    draw_polyhedron(RHOMBIC_DODECAHEDRON, False)


def glutWireRhombicDodecahedron() -> None:
    draw_polyhedron(RHOMBIC_DODECAHEDRON, True)


def glutSolidSierpinskiSponge(num_levels: int, offset: Sequence[float], scale: float) -> None:
    vertices, normals = sierpinski_sponge_arrays(int(num_levels), offset, scale)
    if len(vertices):
        draw_solid(vertices, normals, None, None, 1, 0)


def glutWireSierpinskiSponge(num_levels: int, offset: Sequence[float], scale: float) -> None:
    vertices, normals = sierpinski_sponge_arrays(int(num_levels), offset, scale)
    if len(vertices):
        draw_wire(vertices, normals, None, len(vertices) // 3, 3, gl.GL_LINE_LOOP)


__all__ = [name for name in dir() if name.startswith("glut")]
