"""The GLU tessellator: gluNewTess & co. with PyOpenGL's Python conventions and libGLU's results.

A tessellator collects contours (``gluTessBeginContour`` / ``gluTessVertex(tess, location,
data)`` / ``gluTessEndContour``) between ``gluTessBeginPolygon`` and ``gluTessEndPolygon``, then
calls back with triangles covering the part of the plane the winding rule selects:

* the vertices are projected onto the plane of the polygon as libGLU projects them (the
  ``gluTessNormal`` normal, or one computed from the vertices, the projection dropping the
  normal's longest axis, the orientation flipped when a computed normal makes the polygon
  clockwise), so the triangles face the way libGLU's do;
* one contour whose fan from the first vertex is consistently oriented (any convex polygon) is sent
  as libGLU's fast path sends it, one GL_TRIANGLE_FAN (GL_TRIANGLES for a triangle, GL_LINE_LOOP
  with GLU_TESS_BOUNDARY_ONLY) in the same vertex order;
* anything else goes through :mod:`fixedgl.glu.tess_regions` (exact arithmetic: intersections,
  winding numbers, ear clipping) and is grouped into fans, strips and lone triangles as libGLU's
  ``render.c`` groups them (:mod:`fixedgl.glu.tess_render`). The triangles cover the same region
  as libGLU's, but they are not libGLU's sweep-line triangles, so the primitives, the colors a
  smooth-shaded polygon interpolates inside, and the order of COMBINE calls differ;
* with an edge-flag callback everything is GL_TRIANGLES and the flag (called when it changes,
  before the vertex starting the edge) is true on the region's boundary; with
  GLU_TESS_BOUNDARY_ONLY the region's boundary loops are GL_LINE_LOOPs (holes clockwise);
* vertices at the same projected place are merged (COMBINE with two vertices, weights 0.5, its
  result optional), intersections call COMBINE (GLU_TESS_NEED_COMBINE_CALLBACK through the error
  callback, and no output, if there is none).

Callbacks are Python callables, as PyOpenGL wraps them: BEGIN(type), EDGE_FLAG(flag), VERTEX(data),
END(), ERROR(errno), COMBINE(coords, vertex_data, weights) -> data, and the _DATA forms with the
polygon data as an extra last argument. Errors of use (a missing gluTessBeginContour, a bad
property value) go to the error callback with libGLU's codes, and libGLU's state recovery is kept.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl import convert
from fixedgl.glu import constants as glu
from fixedgl.glu.tess_regions import make_region
from fixedgl.glu.tess_render import group

_DORMANT, _IN_POLYGON, _IN_CONTOUR = 0, 1, 2
MAX_COORD = 1.0e150
_CACHE_SIZE = 100  # libGLU keeps up to this many vertices of a lone contour for its fast path

_MODES = {"fan": gl.GL_TRIANGLE_FAN, "strip": gl.GL_TRIANGLE_STRIP, "triangles": gl.GL_TRIANGLES}
_RULES = {
    glu.GLU_TESS_WINDING_ODD: "odd", glu.GLU_TESS_WINDING_NONZERO: "nonzero",
    glu.GLU_TESS_WINDING_POSITIVE: "positive", glu.GLU_TESS_WINDING_NEGATIVE: "negative",
    glu.GLU_TESS_WINDING_ABS_GEQ_TWO: "abs_geq_two",
}
# which -> (callback name, takes the polygon data).
_CALLBACKS = {
    glu.GLU_TESS_BEGIN: ("begin", False), glu.GLU_TESS_BEGIN_DATA: ("begin", True),
    glu.GLU_TESS_EDGE_FLAG: ("edge_flag", False), glu.GLU_TESS_EDGE_FLAG_DATA: ("edge_flag", True),
    glu.GLU_TESS_VERTEX: ("vertex", False), glu.GLU_TESS_VERTEX_DATA: ("vertex", True),
    glu.GLU_TESS_END: ("end", False), glu.GLU_TESS_END_DATA: ("end", True),
    glu.GLU_TESS_ERROR: ("error", False), glu.GLU_TESS_ERROR_DATA: ("error", True),
    glu.GLU_TESS_COMBINE: ("combine", False), glu.GLU_TESS_COMBINE_DATA: ("combine", True),
}


class _Vertex:
    __slots__ = ("coords", "data")

    def __init__(self, coords: tuple[float, float, float], data: Any) -> None:
        self.coords = coords
        self.data = data


class GLUtesselator:
    """A tessellator object (``gluNewTess``): properties, callbacks and the polygon being built."""

    def __init__(self) -> None:
        self.state = _DORMANT
        self.winding_rule: int = glu.GLU_TESS_WINDING_ODD
        self.boundary_only = False
        self.tolerance = 0.0
        self.normal = (0.0, 0.0, 0.0)
        # name -> (function, takes the polygon data); a _DATA form replaces the plain one's call.
        self.callbacks: dict[tuple[str, bool], Callable[..., Any]] = {}
        self.polygon_data: Any = None
        self.contours: list[list[_Vertex]] = []

    # --- callbacks as libGLU calls them: the _DATA form if set, else the plain one --------------

    def _call(self, name: str, *args: Any) -> Any:
        with_data = self.callbacks.get((name, True))
        if with_data is not None:
            return with_data(*args, self.polygon_data)
        plain = self.callbacks.get((name, False))
        if plain is not None:
            return plain(*args)
        return None

    def _has(self, name: str) -> bool:
        return (name, True) in self.callbacks or (name, False) in self.callbacks

    def error(self, code: int) -> None:
        self._call("error", int(code))

    # --- libGLU's state machine --------------------------------------------------------------------

    def require(self, state: int) -> None:
        """Go to ``state`` one level at a time, reporting each missing call as libGLU does."""
        while self.state != state:
            if self.state < state:
                if self.state == _DORMANT:
                    self.error(glu.GLU_TESS_MISSING_BEGIN_POLYGON)
                    self.begin_polygon(None)
                else:
                    self.error(glu.GLU_TESS_MISSING_BEGIN_CONTOUR)
                    self.begin_contour()
            elif self.state == _IN_CONTOUR:
                self.error(glu.GLU_TESS_MISSING_END_CONTOUR)
                self.state = _IN_POLYGON
            else:
                self.error(glu.GLU_TESS_MISSING_END_POLYGON)
                self.state = _DORMANT
                self.contours = []

    def begin_polygon(self, data: Any) -> None:
        self.require(_DORMANT)
        self.state = _IN_POLYGON
        self.contours = []
        self.polygon_data = data

    def begin_contour(self) -> None:
        self.require(_IN_POLYGON)
        self.state = _IN_CONTOUR
        self.contours.append([])

    def vertex(self, coords: tuple[float, float, float], data: Any) -> None:
        self.require(_IN_CONTOUR)
        clamped = tuple(min(max(c, -MAX_COORD), MAX_COORD) for c in coords)
        if clamped != coords:
            self.error(glu.GLU_TESS_COORD_TOO_LARGE)
        self.contours[-1].append(_Vertex(clamped, data))  # type: ignore[arg-type]

    def end_contour(self) -> None:
        self.require(_IN_CONTOUR)
        self.state = _IN_POLYGON

    def end_polygon(self) -> None:
        self.require(_IN_POLYGON)
        self.state = _DORMANT
        contours = [c for c in self.contours if c]
        self.contours = []
        try:
            self._render(contours)
        finally:
            self.polygon_data = None

    # --- output ------------------------------------------------------------------------------------

    def _render(self, contours: list[list[_Vertex]]) -> None:
        flag_boundary = self._has("edge_flag")
        cached = len(contours) <= 1 and sum(map(len, contours)) <= _CACHE_SIZE
        if cached and not flag_boundary and self._render_single(contours[0] if contours else []):
            return
        vertices = [v for c in contours for v in c]
        if not vertices or any(math.isnan(c) for v in vertices for c in v.coords):
            return  # nothing to draw, or no place to draw it (libGLU's result with NaN is undefined)
        s_unit, t_unit = _projection(self.normal, [v.coords for v in vertices], contours)
        fatal = False

        def place(v: _Vertex) -> tuple[float, float]:
            x, y, z = v.coords
            return (x * s_unit[0] + y * s_unit[1] + z * s_unit[2],
                    x * t_unit[0] + y * t_unit[1] + z * t_unit[2])

        # Merge vertices at the same projected place (libGLU's SpliceMergeVertices).
        where: dict[tuple[float, float], int] = {}
        points: list[tuple[float, float]] = []
        merged: list[_Vertex] = []
        loops: list[list[int]] = []
        for contour in contours:
            loop = []
            for v in contour:
                st = place(v)
                k = where.get(st)
                if k is None:
                    k = where[st] = len(points)
                    points.append(st)
                    merged.append(_Vertex(v.coords, v.data))
                else:
                    data = self._combine(merged[k].coords, [merged[k].data, v.data, None, None],
                                         [0.5, 0.5, 0.0, 0.0])
                    if data is not _MISSING:
                        merged[k].data = data
                loop.append(k)
            loops.append(loop)

        def intersection(sources: Any, weights: Any, _point: Any) -> None:
            nonlocal fatal
            w = [float(np.float32(x)) for x in weights]
            coords = tuple(sum(w[j] * merged[sources[j]].coords[axis] for j in range(4)) for axis in range(3))
            data = self._combine(coords, [merged[j].data for j in sources], w)
            if data is _MISSING:
                if not fatal:
                    self.error(glu.GLU_TESS_NEED_COMBINE_CALLBACK)
                fatal = True
                data = None
            merged.append(_Vertex(coords, data))  # type: ignore[arg-type]

        region, exact = make_region(points, loops, _RULES[self.winding_rule], intersection)
        if fatal:
            return
        if self.boundary_only:
            for loop in region.loops:
                self._call("begin", int(gl.GL_LINE_LOOP))
                for k in loop:
                    self._call("vertex", merged[k].data)
                self._call("end")
            return
        if not region.triangles:
            return
        if not flag_boundary:
            for kind, indices in group(exact, region.triangles):
                self._call("begin", int(_MODES[kind]))
                for k in indices:
                    self._call("vertex", merged[k].data)
                self._call("end")
            return
        self._call("begin", int(gl.GL_TRIANGLES))
        edge_state: bool | None = None
        for triangle, flags in zip(region.triangles, region.flags):
            for k, flag in zip(triangle, flags):
                if flag_boundary and flag != edge_state:
                    edge_state = flag
                    self._call("edge_flag", int(flag))
                self._call("vertex", merged[k].data)
        self._call("end")

    def _combine(self, coords: tuple[float, ...], data: list[Any], weights: list[float]) -> Any:
        if not self._has("combine"):
            return _MISSING
        return self._call("combine", np.array(coords, dtype=np.float64), list(data),
                          np.array(weights, dtype=np.float32))

    def _render_single(self, contour: list[_Vertex]) -> bool:
        """libGLU's fast path for one contour (render.c's RenderCache): True when it handled it."""
        if len(contour) < 3:
            return True  # a degenerate contour: no output
        coords = [v.coords for v in contour]
        normal = self.normal
        if normal == (0.0, 0.0, 0.0):
            normal = _fan_normal(coords, None)[0]
        sign = _fan_normal(coords, normal)[1]
        if sign is None:
            return False  # the fan folds over itself: the general path
        if sign == 0:
            return True
        rule = self.winding_rule
        if (rule == glu.GLU_TESS_WINDING_ABS_GEQ_TWO or (rule == glu.GLU_TESS_WINDING_POSITIVE and sign < 0)
                or (rule == glu.GLU_TESS_WINDING_NEGATIVE and sign > 0)):
            return True
        if self.boundary_only:
            mode = gl.GL_LINE_LOOP
        else:
            mode = gl.GL_TRIANGLE_FAN if len(contour) > 3 else gl.GL_TRIANGLES
        self._call("begin", int(mode))
        order = contour if sign > 0 else [contour[0]] + contour[:0:-1]
        for v in order:
            self._call("vertex", v.data)
        self._call("end")
        return True


_MISSING = object()


def _fan_normal(coords: list[tuple[float, float, float]], check: tuple[float, float, float] | None
                ) -> tuple[tuple[float, float, float], int | None]:
    """render.c's ComputeNormal over the fan from the first vertex: with ``check`` None, a normal
    (back-facing triangles reversed); else the fan's orientation against ``check``: 1, -1, 0 (all
    degenerate) or None (inconsistent)."""
    x0, y0, z0 = coords[0]
    norm = [0.0, 0.0, 0.0] if check is None else list(check)
    sign = 0
    xc, yc, zc = coords[1][0] - x0, coords[1][1] - y0, coords[1][2] - z0
    for x, y, z in coords[2:]:
        xp, yp, zp = xc, yc, zc
        xc, yc, zc = x - x0, y - y0, z - z0
        n = (yp * zc - zp * yc, zp * xc - xp * zc, xp * yc - yp * xc)
        dot = n[0] * norm[0] + n[1] * norm[1] + n[2] * norm[2]
        if check is None:
            factor = 1.0 if dot >= 0 else -1.0
            norm = [norm[i] + factor * n[i] for i in range(3)]
        elif dot != 0:
            new = 1 if dot > 0 else -1
            if sign == -new:
                return tuple(norm), None  # type: ignore[return-value]
            sign = new
    return tuple(norm), sign  # type: ignore[return-value]


def _long_axis(v: tuple[float, ...]) -> int:
    i = 1 if abs(v[1]) > abs(v[0]) else 0
    return 2 if abs(v[2]) > abs(v[i]) else i


def _short_axis(v: tuple[float, ...]) -> int:
    i = 1 if abs(v[1]) < abs(v[0]) else 0
    return 2 if abs(v[2]) < abs(v[i]) else i


def _polygon_normal(coords: list[tuple[float, float, float]]) -> tuple[float, float, float]:
    """normal.c's ComputeNormal: the largest triangle on the two extreme vertices of the widest axis."""
    lows = [min(coords, key=lambda c, i=i: c[i]) for i in range(3)]
    highs = [max(coords, key=lambda c, i=i: c[i]) for i in range(3)]
    extent = [highs[i][i] - lows[i][i] for i in range(3)]
    i = 1 if extent[1] > extent[0] else 0
    i = 2 if extent[2] > extent[i] else i
    if extent[i] <= 0:
        return (0.0, 0.0, 1.0)
    v1, v2 = lows[i], highs[i]
    d1 = [v1[k] - v2[k] for k in range(3)]
    best, norm = 0.0, (0.0, 0.0, 0.0)
    for c in coords:
        d2 = [c[k] - v2[k] for k in range(3)]
        n = (d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0])
        length = n[0] * n[0] + n[1] * n[1] + n[2] * n[2]
        if length > best:
            best, norm = length, n
    if best <= 0:
        unit = [0.0, 0.0, 0.0]
        unit[_short_axis(d1)] = 1.0
        return tuple(unit)  # type: ignore[return-value]
    return norm


def _projection(normal: tuple[float, float, float], coords: list[tuple[float, float, float]],
                contours: list[list[_Vertex]]) -> tuple[list[float], list[float]]:
    """libGLU's (s, t) axes (normal.c's __gl_projectPolygon, axis-aligned projection)."""
    computed = normal == (0.0, 0.0, 0.0)
    if computed:
        normal = _polygon_normal(coords)
    i = _long_axis(normal)
    s_unit, t_unit = [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
    s_unit[(i + 1) % 3] = 1.0
    t_unit[(i + 1) % 3] = 0.0
    t_unit[(i + 2) % 3] = 1.0 if normal[i] > 0 else -1.0
    if computed:
        area = 0.0
        for contour in contours:
            st = [(sum(a * b for a, b in zip(v.coords, s_unit)), sum(a * b for a, b in zip(v.coords, t_unit)))
                  for v in contour]
            for k in range(len(st)):
                (s0, t0), (s1, t1) = st[k], st[(k + 1) % len(st)]
                area += (s0 - s1) * (t0 + t1)
        if area < 0:
            t_unit = [-x for x in t_unit]
    return s_unit, t_unit


# --- the API -------------------------------------------------------------------------------------

def _tess(call: str, tess: Any) -> GLUtesselator:
    if not isinstance(tess, GLUtesselator):
        raise TypeError(f"{call}: expected a tessellator from gluNewTess, got {tess!r}")
    return tess


def gluNewTess() -> GLUtesselator:
    """A new tessellator: GLU_TESS_WINDING_ODD, no boundary-only, tolerance 0, no callbacks."""
    return GLUtesselator()


def gluDeleteTess(tess: Any) -> None:
    """Delete a tessellator; a polygon still being defined is abandoned (with libGLU's errors)."""
    _tess("gluDeleteTess", tess).require(_DORMANT)


def gluTessBeginPolygon(tess: Any, data: Any) -> None:
    """Start a polygon; ``data`` is passed to the _DATA callbacks until gluTessEndPolygon."""
    _tess("gluTessBeginPolygon", tess).begin_polygon(data)


def gluTessBeginContour(tess: Any) -> None:
    _tess("gluTessBeginContour", tess).begin_contour()


def gluTessVertex(tess: Any, location: Any, data: Any = None) -> None:
    """Add a vertex at ``location`` (3 numbers) to the contour; ``data`` is what VERTEX receives."""
    tessellator = _tess("gluTessVertex", tess)
    values = convert.numeric_array("gluTessVertex", location, "3 doubles", count=3).reshape(-1)
    if values.size != 3:
        raise ValueError(f"gluTessVertex: require 3 doubles for array location, got {values.size}")
    tessellator.vertex((float(values[0]), float(values[1]), float(values[2])), data)


def gluTessEndContour(tess: Any) -> None:
    _tess("gluTessEndContour", tess).end_contour()


def gluTessEndPolygon(tess: Any) -> None:
    """Tessellate the polygon and make the callbacks."""
    _tess("gluTessEndPolygon", tess).end_polygon()


def gluTessProperty(tess: Any, which: int, value: float) -> None:
    """GLU_TESS_WINDING_RULE, GLU_TESS_BOUNDARY_ONLY or GLU_TESS_TOLERANCE (0 to 1)."""
    tessellator = _tess("gluTessProperty", tess)
    which = convert.integer("gluTessProperty", which)
    value = convert.scalar("gluTessProperty", value)
    if which == glu.GLU_TESS_TOLERANCE:
        if not 0.0 <= value <= 1.0:
            tessellator.error(glu.GLU_INVALID_VALUE)
            return
        tessellator.tolerance = value
    elif which == glu.GLU_TESS_WINDING_RULE:
        if not math.isfinite(value) or value != math.trunc(value) or value < 0:
            tessellator.error(glu.GLU_INVALID_VALUE)  # not a GLenum
        elif int(value) in _RULES:
            tessellator.winding_rule = convert.named(int(value), _RULES)
        else:
            # libGLU's switch falls through here into the GLU_TESS_BOUNDARY_ONLY case: no error,
            # and boundary-only is turned on.
            tessellator.boundary_only = value != 0
    elif which == glu.GLU_TESS_BOUNDARY_ONLY:
        tessellator.boundary_only = value != 0
    else:
        tessellator.error(glu.GLU_INVALID_ENUM)


def gluGetTessProperty(tess: Any, which: int, data: Any = None) -> float:
    """A property's value as a float (0.0 and GLU_INVALID_ENUM for an unknown one)."""
    tessellator = _tess("gluGetTessProperty", tess)
    which = convert.integer("gluGetTessProperty", which)
    values = {
        glu.GLU_TESS_TOLERANCE: tessellator.tolerance,
        glu.GLU_TESS_WINDING_RULE: float(tessellator.winding_rule),
        glu.GLU_TESS_BOUNDARY_ONLY: float(tessellator.boundary_only),
    }
    if which not in values:
        tessellator.error(glu.GLU_INVALID_ENUM)
        return 0.0
    return values[which]


def gluTessNormal(tess: Any, valueX: float, valueY: float, valueZ: float) -> None:
    """The polygon's normal (0, 0, 0: computed from the vertices)."""
    tessellator = _tess("gluTessNormal", tess)
    tessellator.normal = tuple(convert.scalar("gluTessNormal", v) for v in (valueX, valueY, valueZ))  # type: ignore


def gluTessCallback(tess: Any, which: int, function: Callable[..., Any] | None) -> Callable[..., Any] | None:
    """Set (``None``: remove) a callback; an unknown ``which`` raises ValueError, as in PyOpenGL."""
    tessellator = _tess("gluTessCallback", tess)
    key = _CALLBACKS.get(convert.integer("gluTessCallback", which))
    if key is None:
        raise ValueError(f"Don't have a registered callback type for {which!r}")
    if function is not None and not callable(function):
        raise TypeError(f"gluTessCallback: require a callable callback, got {function!r}")
    if function is None:
        tessellator.callbacks.pop(key, None)
    else:
        tessellator.callbacks[key] = function
    return function


def gluBeginPolygon(tess: Any) -> None:
    """The GLU 1.1 interface: gluTessBeginPolygon(tess, None) and gluTessBeginContour."""
    gluTessBeginPolygon(tess, None)
    gluTessBeginContour(tess)


def gluNextContour(tess: Any, type: int) -> None:
    """The GLU 1.1 interface: the next contour (``type``, GLU_CW, GLU_EXTERIOR..., is ignored)."""
    gluTessEndContour(tess)
    gluTessBeginContour(tess)


def gluEndPolygon(tess: Any) -> None:
    gluTessEndContour(tess)
    gluTessEndPolygon(tess)


GLUtesselatorObj = GLUtesselator  # PyOpenGL's other name for it

__all__ = [
    "GLUtesselator", "GLUtesselatorObj", "gluBeginPolygon", "gluDeleteTess", "gluEndPolygon",
    "gluGetTessProperty", "gluNewTess", "gluNextContour", "gluTessBeginContour", "gluTessBeginPolygon",
    "gluTessCallback", "gluTessEndContour", "gluTessEndPolygon", "gluTessNormal", "gluTessProperty",
    "gluTessVertex",
]
