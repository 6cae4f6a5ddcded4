"""The GLU tessellator (fixedgl.GLU): the region it fills checked against winding numbers computed
here from the contours (the Red Book's tesswind.c shapes, the tess.c star, seeded random
polygons), COMBINE for the intersections, the callbacks' order and forms, edge flags, boundary
loops, and errors. compat_tests/scenes/glu_tess.py and compat_tests/pixel_scenes_tess.py compare
the same calls with the real libGLU on Mesa."""

from __future__ import annotations

import math
import random
from typing import Any

import pytest

import fixedgl.GLU as glu
from compat_tests.scenes.glu_tess import (
    RECT_WITH_HOLE,
    STAR,
    WINDING_SHAPES,
    random_contours,
    recording_tess,
    summary,
    tessellate,
)
from compat_tests.scenes.glu_tess import triangles as triangles_of

GL_LINE_LOOP, GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN = 2, 4, 5, 6

RULES = {
    "GLU_TESS_WINDING_ODD": lambda w: w % 2 == 1,
    "GLU_TESS_WINDING_NONZERO": lambda w: w != 0,
    "GLU_TESS_WINDING_POSITIVE": lambda w: w > 0,
    "GLU_TESS_WINDING_NEGATIVE": lambda w: w < 0,
    "GLU_TESS_WINDING_ABS_GEQ_TWO": lambda w: abs(w) >= 2,
}


def winding_number(point: tuple[float, float], contours: list[Any]) -> int:
    """The winding number of the contours around ``point`` (the crossing rule)."""
    x, y = point
    total = 0
    for contour in contours:
        for k, a in enumerate(contour):
            b = contour[(k + 1) % len(contour)]
            cross = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0])
            if a[1] <= y < b[1] and cross > 0:
                total += 1
            elif b[1] <= y < a[1] and cross < 0:
                total -= 1
    return total


def covering(point: tuple[float, float], triangles: list[Any]) -> int:
    """How many triangles contain ``point`` (strictly inside)."""
    count = 0
    for a, b, c in triangles:
        signs = [(q[0] - p[0]) * (point[1] - p[1]) - (q[1] - p[1]) * (point[0] - p[0])
                 for p, q in ((a, b), (b, c), (c, a))]
        if all(s > 0 for s in signs) or all(s < 0 for s in signs):
            count += 1
    return count


def samples(contours: list[Any], count: int = 40) -> list[tuple[float, float]]:
    """A grid over the contours' bounding box, offset so that no sample lies on a grid-aligned edge."""
    xs = [v[0] for c in contours for v in c]
    ys = [v[1] for c in contours for v in c]
    x0, x1, y0, y1 = min(xs) - 5, max(xs) + 5, min(ys) - 5, max(ys) + 5
    return [(x0 + (x1 - x0) * (i + 0.4371) / count, y0 + (y1 - y0) * (j + 0.5813) / count)
            for i in range(count) for j in range(count)]


def run(contours: list[Any], rule: str = "GLU_TESS_WINDING_ODD", **options: Any) -> list[Any]:
    calls: list[Any] = []
    boundary = options.pop("boundary", False)
    tess = recording_tess(glu, calls, **options)
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, getattr(glu, rule))
    glu.gluTessProperty(tess, glu.GLU_TESS_BOUNDARY_ONLY, 1.0 if boundary else 0.0)
    tessellate(glu, tess, contours)
    glu.gluDeleteTess(tess)
    return calls


def assert_covers_exactly(contours: list[Any], rule: str, calls: list[Any], count: int = 40) -> None:
    """Each sample point is in exactly one triangle where the rule accepts its winding number,
    in none elsewhere."""
    tris = triangles_of(calls)
    inside = RULES[rule]
    # With the normal computed, libGLU looks at the polygon from the side where its contours turn
    # counter-clockwise in sum, so winding numbers are counted from that side.
    side = 1 if signed_area2(contours) >= 0 else -1
    for point in samples(contours, count):
        winding = side * winding_number(point, contours)
        assert covering(point, tris) == (1 if inside(winding) else 0), (rule, point, winding)


def signed_area2(contours: list[Any]) -> float:
    """Twice the contours' summed signed area in the xy plane."""
    return sum(p[0] * q[1] - q[0] * p[1] for c in contours for p, q in zip(c, c[1:] + c[:1]))


SHAPES = {"rect_with_hole": RECT_WITH_HOLE, "star": STAR, **WINDING_SHAPES}


@pytest.mark.parametrize("rule", RULES)
@pytest.mark.parametrize("shape", SHAPES)
def test_region_is_what_the_winding_rule_selects(shape: str, rule: str) -> None:
    calls = run(SHAPES[shape], rule)
    assert_covers_exactly(SHAPES[shape], rule, calls)
    # With the normal computed, the triangles turn the way the contours do in sum (libGLU flips its
    # projection to make that sum positive).
    total = signed_area2(SHAPES[shape])
    for a, b, c in triangles_of(calls):
        assert ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) * total > 0


@pytest.mark.parametrize("seed", range(6))
def test_random_self_intersecting_polygons(seed: int) -> None:
    rng = random.Random(seed)
    contours = [[(rng.uniform(0, 100), rng.uniform(0, 100), 0.0) for _ in range(rng.randint(4, 9))]
                for _ in range(rng.randint(1, 3))]
    for rule in RULES:
        assert_covers_exactly(contours, rule, run(contours, rule))


def _star_intersections() -> list[tuple[float, float]]:
    """Where the star's five edges cross each other (solved here, line by line)."""
    pts = [v[:2] for v in STAR[0]]
    edges = [(pts[k], pts[(k + 1) % 5]) for k in range(5)]
    found = []
    for i in range(5):
        for j in range(i + 2, 5):
            if (i, j) == (0, 4):
                continue
            (p, q), (r, s) = edges[i], edges[j]
            d = (q[0] - p[0]) * (s[1] - r[1]) - (q[1] - p[1]) * (s[0] - r[0])
            t = ((r[0] - p[0]) * (s[1] - r[1]) - (r[1] - p[1]) * (s[0] - r[0])) / d
            u = ((r[0] - p[0]) * (q[1] - p[1]) - (r[1] - p[1]) * (q[0] - p[0])) / d
            if 0 < t < 1 and 0 < u < 1:
                found.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return sorted(found)


def test_star_combines_its_intersections_and_uses_the_new_data() -> None:
    received: list[Any] = []
    tess = glu.gluNewTess()
    vertices: list[Any] = []
    glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, vertices.append)

    def combine(coords: Any, data: Any, weights: Any) -> str:
        received.append((tuple(coords), list(data), list(weights)))
        return f"new{len(received)}"

    glu.gluTessCallback(tess, glu.GLU_TESS_COMBINE, combine)
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_POSITIVE)
    glu.gluTessBeginPolygon(tess, None)
    glu.gluTessBeginContour(tess)
    for k, v in enumerate(STAR[0]):
        glu.gluTessVertex(tess, v, f"v{k}")
    glu.gluTessEndContour(tess)
    glu.gluTessEndPolygon(tess)
    expected = _star_intersections()
    assert len(expected) == 5 and len(received) == 5
    assert sorted((round(c[0], 3), round(c[1], 3)) for c, _, _ in received) == \
        [(round(x, 3), round(y, 3)) for x, y in expected]
    for coords, data, weights in received:
        assert sorted(data) == sorted(set(data)) and all(d.startswith("v") for d in data)
        assert sum(weights) == pytest.approx(1.0, abs=1e-6) and coords[2] == 0.0
    # Every new vertex is used, every original vertex too (the points of the star).
    assert set(vertices) == {f"v{k}" for k in range(5)} | {f"new{k}" for k in range(1, 6)}


def test_missing_combine_reports_need_combine_once_and_draws_nothing() -> None:
    calls = run(STAR, "GLU_TESS_WINDING_POSITIVE", combine=False)
    assert calls == [["error", glu.GLU_TESS_NEED_COMBINE_CALLBACK]]


def test_callbacks_come_in_begin_end_pairs_with_whole_primitives() -> None:
    for shape in SHAPES.values():
        calls = run(shape, "GLU_TESS_WINDING_NONZERO")
        open_mode = None
        count = 0
        for call in calls:
            if call[0] == "begin":
                assert open_mode is None
                open_mode, count = call[1], 0
            elif call[0] == "vertex":
                assert open_mode is not None
                count += 1
            elif call[0] == "end":
                assert open_mode in (GL_TRIANGLES, GL_TRIANGLE_FAN, GL_TRIANGLE_STRIP)
                assert count % 3 == 0 if open_mode == GL_TRIANGLES else count >= 3
                open_mode = None
        assert open_mode is None and calls


def test_single_convex_contour_is_one_fan_in_input_order() -> None:
    square = [[(0, 0, 0), (10, 0, 0), (10, 10, 0), (0, 10, 0)]]
    fan = [["begin", GL_TRIANGLE_FAN]] + [["vertex", list(v)] for v in square[0]] + [["end"]]
    assert run(square) == fan
    # A clockwise square under GLU_TESS_WINDING_POSITIVE with the normal computed: still drawn.
    assert len(run([square[0][::-1]], "GLU_TESS_WINDING_POSITIVE")) == 6


def test_data_forms_receive_the_polygon_data_and_replace_the_plain_callbacks() -> None:
    calls: list[Any] = []
    tess = recording_tess(glu, calls, data_forms=True)
    plain: list[Any] = []
    glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, plain.append)
    tessellate(glu, tess, STAR, data="poly")
    assert not plain
    assert calls and all(call[-1] == "poly" for call in calls)
    assert [c[0] for c in calls].count("combine") == 5


def test_edge_flags_mark_the_boundary_and_change_only_when_needed() -> None:
    calls = run(RECT_WITH_HOLE, edge_flags=True)
    assert [c for c in calls if c[0] == "begin"] == [["begin", GL_TRIANGLES]]
    flags = [c[1] for c in calls if c[0] == "edge_flag"]
    assert all(a != b for a, b in zip(flags, flags[1:]))
    # The flagged edges are the outer square (600) and the hole's three sides.
    hole = RECT_WITH_HOLE[1]
    hole_length = sum(math.dist(hole[k][:2], hole[(k + 1) % 3][:2]) for k in range(3))
    assert summary(calls)["flagged_length"] == pytest.approx(600 + hole_length, abs=0.01)


def test_boundary_only_gives_the_loops_region_on_the_left() -> None:
    calls = run(RECT_WITH_HOLE, boundary=True)
    loops = []
    for call in calls:
        if call[0] == "begin":
            assert call[1] == GL_LINE_LOOP
            loops.append([])
        elif call[0] == "vertex":
            loops[-1].append(call[1])

    def area(loop: list[Any]) -> float:
        return 0.5 * sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(loop, loop[1:] + loop[:1]))

    assert sorted(area(loop) for loop in loops) == [-5000.0, 22500.0]


@pytest.mark.parametrize("contours", [
    [], [[]], [[(1, 2, 0)]], [[(0, 0, 0), (10, 0, 0)]], [[(0, 0, 0), (10, 0, 0), (20, 0, 0), (5, 0, 0)]],
    [[(3, 3, 0)] * 4], [[(0, 0, 0), (10, 10, 0), (20, 20, 0), (10, 10, 0)], [(0, 0, 0), (10, 10, 0)]],
])
def test_degenerate_input_draws_nothing(contours: list[Any]) -> None:
    for combine in (True, False):
        calls = run(contours, combine=combine)
        assert not [c for c in calls if c[0] in ("begin", "vertex", "error")]


def test_state_errors_are_reported_and_recovered() -> None:
    calls: list[Any] = []
    tess = recording_tess(glu, calls)
    glu.gluTessVertex(tess, (0, 0, 0), (0, 0, 0))
    assert calls == [["error", glu.GLU_TESS_MISSING_BEGIN_POLYGON],
                     ["error", glu.GLU_TESS_MISSING_BEGIN_CONTOUR]]
    calls.clear()
    glu.gluTessBeginPolygon(tess, None)
    assert calls == [["error", glu.GLU_TESS_MISSING_END_CONTOUR], ["error", glu.GLU_TESS_MISSING_END_POLYGON]]
    calls.clear()
    glu.gluTessEndPolygon(tess)
    assert calls == []  # the new polygon was empty
    glu.gluTessEndPolygon(tess)
    assert calls == [["error", glu.GLU_TESS_MISSING_BEGIN_POLYGON]]


def test_properties() -> None:
    errors: list[int] = []
    tess = glu.gluNewTess()
    glu.gluTessCallback(tess, glu.GLU_TESS_ERROR, errors.append)
    assert glu.gluGetTessProperty(tess, glu.GLU_TESS_WINDING_RULE) == glu.GLU_TESS_WINDING_ODD
    assert glu.gluGetTessProperty(tess, glu.GLU_TESS_TOLERANCE) == 0.0
    glu.gluTessProperty(tess, glu.GLU_TESS_TOLERANCE, 2.0)
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, 0.5)
    glu.gluTessProperty(tess, glu.GLU_TESS_BEGIN, 1.0)  # a callback, not a property
    assert errors == [glu.GLU_INVALID_VALUE, glu.GLU_INVALID_VALUE, glu.GLU_INVALID_ENUM]
    glu.gluTessProperty(tess, glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_WINDING_ABS_GEQ_TWO)
    assert glu.gluGetTessProperty(tess, glu.GLU_TESS_WINDING_RULE) == glu.GLU_TESS_WINDING_ABS_GEQ_TWO


def test_python_argument_errors() -> None:
    tess = glu.gluNewTess()
    with pytest.raises(ValueError, match="registered callback"):
        glu.gluTessCallback(tess, 12345, print)
    with pytest.raises(TypeError, match="callable"):
        glu.gluTessCallback(tess, glu.GLU_TESS_VERTEX, 3)
    with pytest.raises(TypeError, match="gluTessBeginPolygon"):
        glu.gluTessBeginPolygon("not a tessellator", None)
    glu.gluTessBeginPolygon(tess, None)
    glu.gluTessBeginContour(tess)
    with pytest.raises(ValueError, match="gluTessVertex"):
        glu.gluTessVertex(tess, (1.0, 2.0), None)
    with pytest.raises(TypeError, match="gluTessVertex"):
        glu.gluTessVertex(tess, "abc", None)


def test_old_interface_and_numpy_ctypes_locations() -> None:
    import ctypes

    import numpy as np
    calls: list[Any] = []
    tess = recording_tess(glu, calls)
    glu.gluTessCallback(tess, glu.GLU_VERTEX, lambda k: calls.append(["vertex", k]))
    glu.gluBeginPolygon(tess)
    outer = [(0, 0, 0), (10, 0, 0), (10, 10, 0), (0, 10, 0)]
    inner = [(2, 2, 0), (2, 8, 0), (8, 8, 0), (8, 2, 0)]
    for k, v in enumerate(outer):
        glu.gluTessVertex(tess, np.array(v, dtype=np.float32), k)
    glu.gluNextContour(tess, glu.GLU_INTERIOR)
    for k, v in enumerate(inner):
        glu.gluTessVertex(tess, (ctypes.c_double * 3)(*v), 4 + k)
    glu.gluEndPolygon(tess)
    corners = outer + inner
    tris = [tuple(corners[k] for k in t) for t in triangles_of(calls)]
    assert {c[1] for c in calls if c[0] == "vertex"} == set(range(8))
    assert len(tris) == 8  # the square ring: 8 vertices, one hole
    assert sum(0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
               for a, b, c in tris) == 64


def test_polygon_in_another_plane_and_large_polygons() -> None:
    # In the x = 5 plane, counter-clockwise seen from +x.
    calls = run([[(5, 0, 0), (5, 10, 0), (5, 10, 10), (5, 5, 3), (5, 0, 10)]])
    tris = [tuple((v[1], v[2]) for v in t) for t in triangles_of(calls)]
    assert sum(0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) for a, b, c in tris) == \
        pytest.approx(100 - 0.5 * 10 * 7)
    radius = [100 + 30 * (k % 2) for k in range(300)]
    wiggly = [[(r * math.cos(k * math.pi / 150), r * math.sin(k * math.pi / 150), 0.0)
               for k, r in enumerate(radius)]]
    assert_covers_exactly(wiggly, "GLU_TESS_WINDING_ODD", run(wiggly), count=20)


# Several contours (one may take libGLU's fan fast path, which trusts the fan) with a nonzero
# summed area (with zero, the side libGLU looks from is its computed normal's).
GRID_SEEDS = [s for s in range(200) if len(random_contours(s)) > 1 and signed_area2(random_contours(s))][:16]


@pytest.mark.parametrize("seed", GRID_SEEDS)
def test_grid_polygons_region_flags_and_outline_agree(seed: int) -> None:
    """Integer-grid polygons (shared vertices, collinear and overlapping edges): the region is the
    winding rule's, the edges flagged as boundary and the boundary loops have the region's length
    and area."""
    contours = random_contours(seed)
    for rule in RULES:
        filled = run(contours, rule)
        grid = [(x + 0.1372, y + 0.2913) for x in range(-1, 8) for y in range(-1, 8)]
        side = 1 if signed_area2(contours) > 0 else -1
        tris = triangles_of(filled)
        for point in grid:
            assert covering(point, tris) == (1 if RULES[rule](side * winding_number(point, contours)) else 0)
        flags = summary(run(contours, rule, edge_flags=True))
        outline = summary(run(contours, rule, boundary=True))
        area = summary(filled)["area"]
        assert flags["area"] == pytest.approx(area, abs=1e-6)
        assert outline["loop_area"] == pytest.approx(area, abs=1e-6)
        assert flags["flagged_length"] == pytest.approx(outline["loop_length"], abs=1e-6)
