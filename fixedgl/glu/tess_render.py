"""Triangles to primitives as libGLU's ``render.c`` groups them: for each triangle not yet sent,
the largest fan (around one of its corners) or strip (through one of its edges) of unsent
triangles, greedily; a triangle in no fan or strip of two or more goes into one GL_TRIANGLES
primitive sent last (in reverse order, as libGLU's list is built).

The walks are libGLU's over its half-edge mesh: ``onext`` turns counter-clockwise around an edge's
origin, the left face of an edge lies between it and ``onext``. The mesh here is the triangles'
edges (and their reverses, whose left face may be outside the region), ordered by angle around
each vertex.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import cmp_to_key

from fixedgl.glu.tess_regions import Point, _by_angle

Edge = tuple[int, int]
# ("fan" | "strip" | "triangles", the vertex indices in order) per primitive.
Primitive = tuple[str, list[int]]


class _Mesh:
    def __init__(self, points: list[Point], triangles: Sequence[tuple[int, int, int]]) -> None:
        self.face: dict[Edge, int] = {}
        for f, (a, b, c) in enumerate(triangles):
            for edge in ((a, b), (b, c), (c, a)):
                if edge in self.face:
                    raise ValueError("a directed edge in two triangles")
                self.face[edge] = f
        around: dict[int, list[int]] = {}
        for u, v in list(self.face):
            for p, q in ((u, v), (v, u)):
                targets = around.setdefault(p, [])
                if q not in targets:
                    targets.append(q)
        self.ring: dict[Edge, tuple[Edge, Edge]] = {}  # edge -> (onext, oprev)
        for u, targets in around.items():
            targets.sort(key=cmp_to_key(_by_angle(points[u], points)))
            n = len(targets)
            for k, v in enumerate(targets):
                self.ring[(u, v)] = ((u, targets[(k + 1) % n]), (u, targets[k - 1]))
        self.marked: set[int] = set()

    def marked_face(self, edge: Edge) -> bool:
        f = self.face.get(edge)
        return f is None or f in self.marked

    def onext(self, e: Edge) -> Edge:
        return self.ring[e][0]

    def oprev(self, e: Edge) -> Edge:
        return self.ring[e][1]

    def lnext(self, e: Edge) -> Edge:
        return self.oprev((e[1], e[0]))

    def dprev(self, e: Edge) -> Edge:
        u, v = self.lnext(e)
        return (v, u)

    def dnext(self, e: Edge) -> Edge:
        u, v = self.onext((e[1], e[0]))
        return (v, u)


def _maximum_fan(mesh: _Mesh, origin: Edge) -> tuple[int, Edge, str]:
    trail: list[int] = []
    e = origin
    while not mesh.marked_face(e):
        trail.append(mesh.face[e])
        mesh.marked.add(mesh.face[e])
        e = mesh.onext(e)
    e = origin
    while not mesh.marked_face((e[1], e[0])):
        trail.append(mesh.face[(e[1], e[0])])
        mesh.marked.add(mesh.face[(e[1], e[0])])
        e = mesh.oprev(e)
    mesh.marked.difference_update(trail)
    return len(trail), e, "fan"


def _maximum_strip(mesh: _Mesh, origin: Edge) -> tuple[int, Edge, str]:
    trail: list[int] = []

    def add(face: int) -> None:
        trail.append(face)
        mesh.marked.add(face)

    tail = head = 0
    e = origin
    while not mesh.marked_face(e):
        add(mesh.face[e])
        tail += 1
        e = mesh.dprev(e)
        if mesh.marked_face(e):
            break
        add(mesh.face[e])
        tail += 1
        e = mesh.onext(e)
    e_tail = e
    e = origin
    while not mesh.marked_face((e[1], e[0])):
        add(mesh.face[(e[1], e[0])])
        head += 1
        e = mesh.oprev(e)
        if mesh.marked_face((e[1], e[0])):
            break
        add(mesh.face[(e[1], e[0])])
        head += 1
        e = mesh.dnext(e)
    e_head = e
    mesh.marked.difference_update(trail)
    size = tail + head
    if tail % 2 == 0:
        return size, (e_tail[1], e_tail[0]), "strip"
    if head % 2 == 0:
        return size, e_head, "strip"
    return size - 1, mesh.onext(e_head), "strip"


def _render_fan(mesh: _Mesh, e: Edge) -> list[int]:
    vertices = [e[0], e[1]]
    while not mesh.marked_face(e):
        mesh.marked.add(mesh.face[e])
        e = mesh.onext(e)
        vertices.append(e[1])
    return vertices


def _render_strip(mesh: _Mesh, e: Edge) -> list[int]:
    vertices = [e[0], e[1]]
    while not mesh.marked_face(e):
        mesh.marked.add(mesh.face[e])
        e = mesh.dprev(e)
        vertices.append(e[0])
        if mesh.marked_face(e):
            break
        mesh.marked.add(mesh.face[e])
        e = mesh.onext(e)
        vertices.append(e[1])
    return vertices


def group(points: list[Point], triangles: Sequence[tuple[int, int, int]]) -> list[Primitive]:
    """The primitives libGLU's render.c would make of these (counter-clockwise) triangles."""
    try:
        mesh = _Mesh(points, triangles)
    except ValueError:  # not a proper triangulation (cannot happen for ear clipping): no grouping
        return [("triangles", [v for t in triangles for v in t])] if triangles else []
    primitives: list[Primitive] = []
    lonely: list[int] = []
    for f, (a, b, _) in enumerate(triangles):
        if f in mesh.marked:
            continue
        start: Edge = (a, b)
        best: tuple[int, Edge, str] = (1, start, "triangle")
        edges = (start, mesh.lnext(start), _lprev(mesh, start))
        for walk in (_maximum_fan, _maximum_strip):
            for edge in edges:
                candidate = walk(mesh, edge)
                if candidate[0] > best[0]:
                    best = candidate
        _, e, kind = best
        if kind == "fan":
            primitives.append(("fan", _render_fan(mesh, e)))
        elif kind == "strip":
            primitives.append(("strip", _render_strip(mesh, e)))
        else:
            mesh.marked.add(f)
            lonely.append(f)
    if lonely:
        primitives.append(("triangles", [v for f in reversed(lonely) for v in triangles[f]]))
    return primitives


def _lprev(mesh: _Mesh, e: Edge) -> Edge:
    u, v = mesh.onext(e)
    return (v, u)
