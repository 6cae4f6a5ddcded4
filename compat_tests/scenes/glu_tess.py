"""The GLU tessellator against the real libGLU (PyOpenGL's ``OpenGL.GLU`` tessellator on Mesa's
libGLU.so.1): what the callbacks receive, reduced to what any correct tessellation shares.

libGLU's sweep line chooses its own triangles, fans and strips; fixedgl's triangulation is another
one. So the scenes compare, per polygon and winding rule: the covered area (the sum of the
triangles' signed areas, which is also their orientation) and the sum of their absolute areas
(equal only if no triangle is flipped), the intersection vertices the COMBINE callback is asked
for, the length of the edges flagged as boundary, the boundary loops (their number, total length
and signed area), and the error callback's codes. A single convex contour goes through libGLU's
fast path and is compared call by call. Pixel scenes in :mod:`compat_tests.pixel_scenes_tess`
compare the frames.

The shapes are the Red Book's: ``tess.c`` (a rectangle with a triangular hole, a self-intersecting
star) and ``tesswind.c`` (nested rectangles both ways round, a spiral, overlapping quads and a
triangle).
"""

from __future__ import annotations

from typing import Any

from compat_tests.mesa import GLModule, scene

Contour = list[tuple[float, float, float]]

RECT_WITH_HOLE: list[Contour] = [
    [(50, 50, 0), (200, 50, 0), (200, 200, 0), (50, 200, 0)],
    [(75, 75, 0), (125, 175, 0), (175, 75, 0)],
]
STAR: list[Contour] = [[(250, 50, 0), (325, 200, 0), (400, 50, 0), (250, 150, 0), (400, 150, 0)]]

_RECTS = [(50, 50, 0), (300, 50, 0), (300, 300, 0), (50, 300, 0),
          (100, 100, 0), (250, 100, 0), (250, 250, 0), (100, 250, 0),
          (150, 150, 0), (200, 150, 0), (200, 200, 0), (150, 200, 0)]
_SPIRAL = [(400, 250, 0), (400, 50, 0), (50, 50, 0), (50, 400, 0), (350, 400, 0), (350, 100, 0),
           (100, 100, 0), (100, 350, 0), (300, 350, 0), (300, 150, 0), (150, 150, 0), (150, 300, 0),
           (250, 300, 0), (250, 200, 0), (200, 200, 0), (200, 250, 0)]
# tesswind.c's four polygons.
WINDING_SHAPES: dict[str, list[Contour]] = {
    "nested_same_way": [_RECTS[0:4], _RECTS[4:8], _RECTS[8:12]],
    "nested_alternating": [_RECTS[0:4], _RECTS[7:3:-1], _RECTS[11:7:-1]],
    "spiral": [_SPIRAL],
    "quads_and_triangle": [
        [(50, 150, 0), (350, 150, 0), (350, 200, 0), (50, 200, 0)],
        [(100, 100, 0), (300, 100, 0), (300, 350, 0), (100, 350, 0)],
        [(200, 50, 0), (250, 300, 0), (150, 300, 0)],
    ],
}
RULES = ("GLU_TESS_WINDING_ODD", "GLU_TESS_WINDING_NONZERO", "GLU_TESS_WINDING_POSITIVE",
         "GLU_TESS_WINDING_NEGATIVE", "GLU_TESS_WINDING_ABS_GEQ_TWO")


def glu_for(gl: GLModule) -> Any:
    """The GLU that goes with ``gl``: PyOpenGL's on Mesa, fixedgl's on fixedgl."""
    if gl.__name__.startswith("OpenGL"):
        import OpenGL.GLU as glu_module
    else:
        import fixedgl.GLU as glu_module
    return glu_module


def recording_tess(glu: Any, calls: list[Any], *, edge_flags: bool = False, combine: bool = True,
                   data_forms: bool = False) -> Any:
    """A tessellator whose callbacks append ``[name, *args]`` to ``calls`` (vertex data are the
    coordinates as a tuple; COMBINE returns the new coordinates)."""
    tess = glu.gluNewTess()
    if data_forms:
        glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN_DATA, lambda t, d: calls.append(["begin", int(t), d]))
        glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX_DATA, lambda v, d: calls.append(["vertex", list(v), d]))
        glu.gluTessCallback(tess, glu.GLU_TESS_END_DATA, lambda d: calls.append(["end", d]))
        glu.gluTessCallback(tess, glu.GLU_TESS_ERROR_DATA, lambda e, d: calls.append(["error", int(e), d]))
        if edge_flags:
            glu.gluTessCallback(tess, glu.GLU_TESS_EDGE_FLAG_DATA,
                                lambda f, d: calls.append(["edge_flag", int(f), d]))
        if combine:
            glu.gluTessCallback(tess, glu.GLU_TESS_COMBINE_DATA, lambda c, v, w, d: _combined(calls, c, d))
        return tess
    glu.gluTessCallback(tess, glu.GLU_TESS_BEGIN, lambda t: calls.append(["begin", int(t)]))
    glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, lambda v: calls.append(["vertex", list(v)]))
    glu.gluTessCallback(tess, glu.GLU_TESS_END, lambda: calls.append(["end"]))
    glu.gluTessCallback(tess, glu.GLU_TESS_ERROR, lambda e: calls.append(["error", int(e)]))
    if edge_flags:
        glu.gluTessCallback(tess, glu.GLU_TESS_EDGE_FLAG, lambda f: calls.append(["edge_flag", int(f)]))
    if combine:
        glu.gluTessCallback(tess, glu.GLU_TESS_COMBINE, lambda c, v, w: _combined(calls, c, None))
    return tess


def _combined(calls: list[Any], coords: Any, data: Any) -> tuple[float, ...]:
    point = tuple(float(c) for c in coords)
    calls.append(["combine", [round(c, 3) for c in point]] + ([data] if data is not None else []))
    return point


def tessellate(glu: Any, tess: Any, contours: list[Contour], data: Any = None) -> None:
    glu.gluTessBeginPolygon(tess, data)
    for contour in contours:
        glu.gluTessBeginContour(tess)
        for vertex in contour:
            glu.gluTessVertex(tess, vertex, vertex)
        glu.gluTessEndContour(tess)
    glu.gluTessEndPolygon(tess)


def primitives(calls: list[Any]) -> list[tuple[int, list[tuple[list[float], int]]]]:
    """(mode, [(vertex, edge flag in effect)]) per begin/end pair."""
    result: list[tuple[int, list[tuple[list[float], int]]]] = []
    flag = 1
    for call in calls:
        if call[0] == "begin":
            result.append((call[1], []))
        elif call[0] == "edge_flag":
            flag = call[1]
        elif call[0] == "vertex":
            result[-1][1].append((call[1], flag))
    return result


def triangles(calls: list[Any]) -> list[tuple[Any, Any, Any]]:
    """Every triangle the primitives make (GL_TRIANGLES, _FAN, _STRIP), in GL's vertex order."""
    found = []
    for mode, vertices in primitives(calls):
        points = [v for v, _ in vertices]
        if mode == 4:  # GL_TRIANGLES
            found += [tuple(points[k:k + 3]) for k in range(0, len(points) - 2, 3)]
        elif mode == 6:  # GL_TRIANGLE_FAN
            found += [(points[0], points[k], points[k + 1]) for k in range(1, len(points) - 1)]
        elif mode == 5:  # GL_TRIANGLE_STRIP
            found += [(points[k], points[k + 1], points[k + 2]) if k % 2 == 0 else
                      (points[k + 1], points[k], points[k + 2]) for k in range(len(points) - 2)]
    return found


def _area(a: Any, b: Any, c: Any) -> float:
    return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))


def summary(calls: list[Any]) -> dict[str, Any]:
    """What every correct tessellation of the same polygon shares (see the module docstring)."""
    tris = triangles(calls)
    flagged = 0.0
    for mode, vertices in primitives(calls):
        if mode == 4:
            for k in range(0, len(vertices) - 2, 3):
                corner = vertices[k:k + 3]
                for j in range(3):
                    (p, f), (q, _) = corner[j], corner[(j + 1) % 3]
                    if f:
                        flagged += ((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2) ** 0.5
    loops = [[v for v, _ in vertices] for mode, vertices in primitives(calls) if mode == 2]
    return {
        "area": round(sum(_area(*t) for t in tris), 2),
        "abs_area": round(sum(abs(_area(*t)) for t in tris), 2),
        "combined": sorted(c[1] for c in calls if c[0] == "combine"),
        "errors": [c[1] for c in calls if c[0] == "error"],
        "flagged_length": round(flagged, 2),
        "loops": len(loops),
        "loop_length": round(sum(((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2) ** 0.5
                                 for loop in loops for p, q in zip(loop, loop[1:] + loop[:1])), 2),
        "loop_area": round(sum(_area(loop[0], p, q)
                               for loop in loops for p, q in zip(loop[1:], loop[2:])), 2),
        "modes": sorted({mode for mode, _ in primitives(calls)}),
    }


def _run(gl: GLModule, contours: list[Contour], rule: str, **options: Any) -> dict[str, Any]:
    glu = glu_for(gl)
    calls: list[Any] = []
    boundary = options.pop("boundary", False)
    normal = options.pop("normal", None)
    tess = recording_tess(glu, calls, **options)
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, getattr(glu, rule))
    if boundary:
        glu.gluTessProperty(tess, glu.GLU_TESS_BOUNDARY_ONLY, 1.0)
    if normal is not None:
        glu.gluTessNormal(tess, *normal)
    tessellate(glu, tess, contours)
    glu.gluDeleteTess(tess)
    return comparable(summary(calls), bool(options.get("edge_flags")))


def comparable(result: dict[str, Any], edge_flags: bool) -> dict[str, Any]:
    """Without an edge-flag callback libGLU sends fans and strips where fixedgl sends triangles:
    the primitive modes and (absent) flags are left out."""
    if not edge_flags:
        result.pop("modes")
        result.pop("flagged_length")
    return result


def _all_shapes(gl: GLModule, **options: Any) -> dict[str, Any]:
    shapes = {"rect_with_hole": RECT_WITH_HOLE, "star": STAR, **WINDING_SHAPES}
    return {f"{name}/{rule}": _run(gl, contours, rule, **dict(options))
            for name, contours in shapes.items() for rule in RULES}


@scene
def glu_tess_regions(gl: GLModule) -> Any:
    """Every shape under every winding rule: area, orientation and intersections."""
    return _all_shapes(gl)


@scene
def glu_tess_edge_flags(gl: GLModule) -> Any:
    """With an edge-flag callback: GL_TRIANGLES only, the boundary's length flagged."""
    return _all_shapes(gl, edge_flags=True)


@scene
def glu_tess_boundary_only(gl: GLModule) -> Any:
    """GLU_TESS_BOUNDARY_ONLY: the region's outline as GL_LINE_LOOPs."""
    return _all_shapes(gl, boundary=True)


@scene
def glu_tess_normals(gl: GLModule) -> Any:
    """The projection: clockwise and counter-clockwise polygons, with the normal computed, given
    along +z and -z, and polygons in the x = 1 and y = 2 planes (the triangles' orientation is in
    the area's sign)."""
    concave = [(0, 0, 0), (100, 0, 0), (100, 100, 0), (50, 40, 0), (0, 100, 0)]
    out: dict[str, Any] = {}
    for name, contour in (("ccw", concave), ("cw", concave[::-1])):
        for normal in (None, (0, 0, 1), (0, 0, -1)):
            for rule in ("GLU_TESS_WINDING_ODD", "GLU_TESS_WINDING_POSITIVE", "GLU_TESS_WINDING_NEGATIVE"):
                out[f"{name}/{normal}/{rule}"] = _run(gl, [contour], rule, normal=normal)
    yz = [(1.0, y, z) for _, y, z in ((0, *p[:2]) for p in concave)]
    xz = [(x, 2.0, z) for x, _, z in ((p[0], 0, p[1]) for p in concave)]
    for name, contour in (("plane_x", yz), ("plane_y", xz)):
        calls: list[Any] = []
        glu = glu_for(gl)
        tess = recording_tess(glu, calls)
        tessellate(glu, tess, [contour])
        # The area in the plane: project along the polygon's axis by hand.
        axes = (1, 2) if name == "plane_x" else (0, 2)
        tris = [tuple((v[axes[0]], v[axes[1]]) for v in t) for t in triangles(calls)]
        out[name] = [round(sum(_area(*t) for t in tris), 2), round(sum(abs(_area(*t)) for t in tris), 2)]
    return out


@scene
def glu_tess_fast_path(gl: GLModule) -> Any:
    """Single convex contours (libGLU's fast path): the exact callbacks, data forms included, for
    each winding rule and boundary-only, both orientations, a triangle and a pentagon."""
    glu = glu_for(gl)
    pentagon = [(0, 0, 0), (100, 0, 0), (130, 60, 0), (50, 110, 0), (-30, 60, 0)]
    triangle = [(0, 0, 0), (100, 0, 0), (0, 100, 0)]
    out: dict[str, Any] = {}
    for name, contour in (("pentagon", pentagon), ("pentagon_cw", pentagon[::-1]), ("triangle", triangle)):
        for rule in RULES:
            for normal in (None, (0, 0, 1)):
                for boundary in (False, True):
                    calls: list[Any] = []
                    tess = recording_tess(glu, calls, data_forms=True)
                    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, getattr(glu, rule))
                    glu.gluTessProperty(tess, glu.GLU_TESS_BOUNDARY_ONLY, 1.0 if boundary else 0.0)
                    if normal:
                        glu.gluTessNormal(tess, *normal)
                    tessellate(glu, tess, [contour], data="polygon")
                    out[f"{name}/{rule}/{normal}/{boundary}"] = calls
    return out


@scene
def glu_tess_degenerate(gl: GLModule) -> Any:
    """Input with nothing to fill: no vertex, one, two, collinear, a repeated point, a contour that
    goes back over itself, an empty contour next to a real one; and a polygon needing COMBINE
    without one (GLU_TESS_NEED_COMBINE_CALLBACK)."""
    glu = glu_for(gl)
    cases: dict[str, list[Contour]] = {
        "empty": [],
        "empty_contour": [[]],
        "one": [[(1, 2, 0)]],
        "two": [[(0, 0, 0), (10, 0, 0)]],
        "collinear": [[(0, 0, 0), (10, 0, 0), (20, 0, 0), (5, 0, 0)]],
        "same_point": [[(3, 3, 0), (3, 3, 0), (3, 3, 0)]],
        "back_and_forth": [[(0, 0, 0), (10, 10, 0), (20, 20, 0), (10, 10, 0)]],
        "zero_area_two_contours": [[(0, 0, 0), (10, 0, 0), (10, 10, 0)],
                                   [(10, 10, 0), (10, 0, 0), (0, 0, 0)]],
        "empty_then_square": [[], [(0, 0, 0), (10, 0, 0), (10, 10, 0), (0, 10, 0)]],
        "repeated_vertex": [[(0, 0, 0), (10, 0, 0), (10, 0, 0), (10, 10, 0), (0, 10, 0)]],
        "bowtie": [[(0, 0, 0), (10, 10, 0), (10, 0, 0), (0, 10, 0)]],
    }
    out: dict[str, Any] = {}
    for name, contours in cases.items():
        for combine in (True, False):
            calls: list[Any] = []
            tess = recording_tess(glu, calls, combine=combine)
            tessellate(glu, tess, contours)
            out[f"{name}/{combine}"] = comparable(summary(calls), False)
    return out


@scene
def glu_tess_errors(gl: GLModule) -> Any:
    """Calls out of order (libGLU reports each missing call and recovers), bad properties, and
    gluGetTessProperty's values and defaults."""
    glu = glu_for(gl)
    calls: list[Any] = []
    tess = recording_tess(glu, calls)
    out: dict[str, Any] = {}

    def step(name: str, action: Any) -> None:
        calls.clear()
        result = action()
        out[name] = [calls[:], None if result is None else float(result)]

    square = [(0, 0, 0), (10, 0, 0), (10, 10, 0), (0, 10, 0)]
    get = glu.gluGetTessProperty
    step("default_rule", lambda: get(tess, glu.GLU_TESS_WINDING_RULE))
    step("default_boundary", lambda: get(tess, glu.GLU_TESS_BOUNDARY_ONLY))
    step("default_tolerance", lambda: get(tess, glu.GLU_TESS_TOLERANCE))
    step("get_bad_enum", lambda: get(tess, glu.GLU_TESS_BEGIN))
    step("rule_bad", lambda: glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, 12345))
    step("rule_fraction", lambda: glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, 100130.5))
    step("rule_after_bad", lambda: get(tess, glu.GLU_TESS_WINDING_RULE))
    step("boundary_after_bad_rule", lambda: get(tess, glu.GLU_TESS_BOUNDARY_ONLY))
    step("boundary_reset", lambda: glu.gluTessProperty(tess, glu.GLU_TESS_BOUNDARY_ONLY, 0.0))
    step("rule_nonzero", lambda: glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE,
                                                     glu.GLU_TESS_WINDING_NONZERO))
    step("rule_now", lambda: get(tess, glu.GLU_TESS_WINDING_RULE))
    step("tolerance_negative", lambda: glu.gluTessProperty(tess, glu.GLU_TESS_TOLERANCE, -0.5))
    step("tolerance_big", lambda: glu.gluTessProperty(tess, glu.GLU_TESS_TOLERANCE, 1.5))
    step("tolerance_ok", lambda: glu.gluTessProperty(tess, glu.GLU_TESS_TOLERANCE, 0.25))
    step("tolerance_now", lambda: get(tess, glu.GLU_TESS_TOLERANCE))
    step("boundary_two", lambda: glu.gluTessProperty(tess, glu.GLU_TESS_BOUNDARY_ONLY, 2.0))
    step("boundary_now", lambda: get(tess, glu.GLU_TESS_BOUNDARY_ONLY))
    step("boundary_off", lambda: glu.gluTessProperty(tess, glu.GLU_TESS_BOUNDARY_ONLY, 0.0))
    step("property_bad_enum", lambda: glu.gluTessProperty(tess, glu.GLU_TESS_VERTEX, 1.0))

    def vertex_without_begin() -> None:
        for v in square:
            glu.gluTessVertex(tess, v, v)
        glu.gluTessEndContour(tess)
        glu.gluTessEndPolygon(tess)

    step("vertex_without_begin_polygon", vertex_without_begin)

    def contour_without_polygon() -> None:
        glu.gluTessBeginContour(tess)
        for v in square:
            glu.gluTessVertex(tess, v, v)
        glu.gluTessEndPolygon(tess)

    step("contour_without_polygon_and_end_contour", contour_without_polygon)
    step("end_contour_dormant", lambda: glu.gluTessEndContour(tess))
    step("end_polygon_dormant", lambda: glu.gluTessEndPolygon(tess))

    def begin_twice() -> None:
        glu.gluTessBeginPolygon(tess, None)
        glu.gluTessBeginContour(tess)
        for v in square:
            glu.gluTessVertex(tess, v, v)
        glu.gluTessBeginPolygon(tess, None)
        glu.gluTessBeginContour(tess)
        for v in square[:3]:
            glu.gluTessVertex(tess, v, v)
        glu.gluTessEndContour(tess)
        glu.gluTessEndPolygon(tess)

    step("begin_polygon_inside_contour", begin_twice)

    def old_interface() -> None:
        glu.gluBeginPolygon(tess)
        for v in square:
            glu.gluTessVertex(tess, v, v)
        glu.gluNextContour(tess, glu.GLU_INTERIOR)
        for v in [(2, 2, 0), (2, 8, 0), (8, 8, 0), (8, 2, 0)]:
            glu.gluTessVertex(tess, v, v)
        glu.gluEndPolygon(tess)

    step("old_interface_square_with_hole", lambda: (old_interface(), None)[1])
    old = out["old_interface_square_with_hole"][0]
    out["old_interface_square_with_hole"] = comparable(summary(old), False)

    def delete_inside_contour() -> None:
        glu.gluTessBeginPolygon(tess, None)
        glu.gluTessBeginContour(tess)
        glu.gluTessVertex(tess, square[0], square[0])
        glu.gluDeleteTess(tess)

    step("delete_inside_contour", delete_inside_contour)
    return out


def random_contours(seed: int) -> list[Contour]:
    """One to three contours of 3 to 7 vertices on a 7 x 7 integer grid: crossings, shared
    vertices, collinear and overlapping edges, repeated points."""
    import random

    rng = random.Random(seed)
    return [[(float(rng.randint(0, 6)), float(rng.randint(0, 6)), 0.0) for _ in range(rng.randint(3, 7))]
            for _ in range(rng.randint(1, 3))]


@scene(abs_tol=2e-3)  # COMBINE's coordinates carry libGLU's float32 weights, rounded to 3 places
def glu_tess_random_grid_polygons(gl: GLModule) -> Any:
    """Seeded random polygons on an integer grid, every winding rule: area, orientation, the
    outline's length and area, and the distinct intersection points other than the input
    vertices. Left out, as the sweep's order decides them: how many times COMBINE is called at one
    place (where three edges cross, libGLU makes two vertices and merges them; where an edge runs
    through a vertex it may make an intersection there and merge it with the vertex, fixedgl just
    splits the edge) and the number of loops (where the outline touches itself at a vertex, libGLU
    may run on through it as one loop or close two: 3 of these 200 outlines)."""
    out: dict[str, Any] = {}
    for seed in range(40):
        contours = random_contours(seed)
        given = {tuple(round(c, 3) for c in vertex) for contour in contours for vertex in contour}
        for rule in RULES:
            for options in ({}, {"boundary": True}):
                result = _run(gl, contours, rule, **options)
                result["combined"] = sorted({tuple(p) for p in result["combined"]} - given)
                result.pop("loops")
                out[f"{seed}/{rule}/{bool(options)}"] = result
    return out
