"""The geometry behind the GLU tessellator: which part of the plane a set of contours covers under
a winding rule, cut into triangles that use only the contours' vertices and their intersections.

libGLU finds the region with a sweep line over a half-edge mesh. This module computes the same
region another way, with exact rational arithmetic so that no rounding can make the topology
inconsistent:

1. every pair of edges is intersected; edges are split where they cross (a new vertex, for which
   the tessellator's COMBINE callback supplies the data), where a vertex lies on them, and where
   collinear edges overlap; coincident edges are merged, their windings added;
2. the split edges form a planar arrangement; its faces are traced (face on the left of each
   half-edge) and each face's winding number is found from its neighbours' (crossing an edge
   changes the winding number by the edge's net multiplicity), starting from the winding number
   of a point just outside each connected piece;
3. the faces whose winding number the rule accepts (with the pieces nested inside them as holes)
   are triangulated by ear clipping, holes joined to the outer boundary by bridges.

Edges whose net multiplicity is zero (a contour going back over itself) separate nothing and are
dropped, as libGLU drops them. The result: triangles counter-clockwise in (s, t), each with the
flag libGLU gives to its edges (True on the region's boundary), and the boundary loops.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cmp_to_key
from typing import Any

Point = tuple[float | Fraction, float | Fraction]  # input floats; intersections are Fractions
# A new intersection vertex, already appended to the points: (the four vertices of the two crossing
# edges, libGLU's weights for them, the exact point).
Combine = Callable[[Sequence[int], Sequence[float], Point], None]


def orient(a: Point, b: Point, c: Point) -> int:
    """The sign of the turn a -> b -> c: 1 counter-clockwise, -1 clockwise, 0 collinear, exactly.

    Coordinates are floats (the input) or Fractions (intersections). With floats only, the
    determinant is first computed in floating point and trusted when it is far enough from zero
    (a bound well above Shewchuk's for orient2d); otherwise it is computed in rationals.
    """
    ax, ay = a
    bx, by = b
    cx, cy = c
    if type(ax) is float and type(ay) is float and type(bx) is float and type(by) is float \
            and type(cx) is float and type(cy) is float:
        left = (bx - ax) * (cy - ay)
        right = (by - ay) * (cx - ax)
        det = left - right
        bound = 1e-14 * (abs(left) + abs(right))
        if det > bound:
            return 1
        if -det > bound:
            return -1
    ax, ay, bx, by, cx, cy = map(Fraction, (ax, ay, bx, by, cx, cy))
    d = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
    return (d > 0) - (d < 0)


def _between(a: Point, b: Point, p: Point) -> bool:
    """For p collinear with a-b: p strictly between a and b."""
    if a[0] != b[0]:
        return min(a[0], b[0]) < p[0] < max(a[0], b[0])
    return min(a[1], b[1]) < p[1] < max(a[1], b[1])


def accepts(rule: str, winding: int) -> bool:
    """Whether a winding number is inside under a winding rule (the Red Book's five)."""
    if rule == "odd":
        return winding % 2 == 1
    if rule == "nonzero":
        return winding != 0
    if rule == "positive":
        return winding > 0
    if rule == "negative":
        return winding < 0
    return abs(winding) >= 2


@dataclass
class Region:
    """The tessellated region: triangles as vertex indices with per-edge boundary flags."""

    triangles: list[tuple[int, int, int]] = field(default_factory=list)
    # flags[k][j]: the edge from triangles[k][j] to the next corner lies on the region's boundary.
    flags: list[tuple[bool, bool, bool]] = field(default_factory=list)
    loops: list[list[int]] = field(default_factory=list)  # boundary loops, region on the left


class Arrangement:
    """Contours over a growing vertex list: ``points`` holds every vertex's exact (s, t)."""

    def __init__(self, points: list[Point], combine: Combine) -> None:
        self.points = points
        self.combine = combine
        self.index: dict[Point, int] = {}
        for i, p in enumerate(points):
            self.index.setdefault(p, i)

    def _vertex_at(self, p: Point, sources: Sequence[int], weights: Sequence[float]) -> int:
        found = self.index.get(p)
        if found is None:
            found = self.index[p] = len(self.points)
            self.points.append(p)
            self.combine(sources, weights, p)
        return found

    # --- step 1: split edges ---------------------------------------------------------------------

    def split(self, edges: list[tuple[int, int]]) -> dict[tuple[int, int], int]:
        """Directed edges (with repeats) -> {(u, v) with u < v: net multiplicity u -> v}, split so
        that edges meet only at their ends. Zero multiplicities are dropped."""
        pts = self.points
        cuts: list[list[int]] = [[] for _ in edges]
        boxes = []
        for u, v in edges:
            (x0, y0), (x1, y1) = pts[u], pts[v]
            boxes.append((min(x0, x1), max(x0, x1), min(y0, y1), max(y0, y1)))
        by_left = sorted(range(len(edges)), key=lambda k: boxes[k][0])
        for n, i in enumerate(by_left):
            a, b = edges[i]
            bi = boxes[i]
            for j in by_left[n + 1:]:
                bj = boxes[j]
                if bj[0] > bi[1]:
                    break  # this and every later edge start right of edge i
                if bi[3] < bj[2] or bj[3] < bi[2]:
                    continue
                c, d = edges[j]
                self._intersect(i, a, b, j, c, d, cuts)
        merged: dict[tuple[int, int], int] = {}
        for (u, v), extra in zip(edges, cuts):
            chain = [u] + self._along(u, v, extra) + [v]
            for p, q in zip(chain, chain[1:]):
                if p == q:
                    continue
                key, sign = ((p, q), 1) if p < q else ((q, p), -1)
                merged[key] = merged.get(key, 0) + sign
        return {k: w for k, w in merged.items() if w}

    def _intersect(self, i: int, a: int, b: int, j: int, c: int, d: int, cuts: list[list[int]]) -> None:
        pts = self.points
        pa, pb, pc, pd = pts[a], pts[b], pts[c], pts[d]
        o1, o2 = orient(pa, pb, pc), orient(pa, pb, pd)
        o3, o4 = orient(pc, pd, pa), orient(pc, pd, pb)
        if o1 * o2 < 0 and o3 * o4 < 0:
            cross = self._crossing(a, b, c, d)
            cuts[i].append(cross)
            cuts[j].append(cross)
            return
        # Touching: a vertex of one edge on the inside of the other (collinear overlaps included).
        for vertex, on, (p, q) in ((c, i, (pa, pb)), (d, i, (pa, pb)), (a, j, (pc, pd)), (b, j, (pc, pd))):
            if orient(p, q, pts[vertex]) == 0 and _between(p, q, pts[vertex]):
                cuts[on].append(vertex)

    def _crossing(self, a: int, b: int, c: int, d: int) -> int:
        """The vertex where edges a-b and c-d cross, with libGLU's weights (by L1 distance)."""
        pts = self.points
        ax, ay, bx, by, cx, cy, dx, dy = map(Fraction, (*pts[a], *pts[b], *pts[c], *pts[d]))
        denom = (bx - ax) * (dy - cy) - (by - ay) * (dx - cx)
        t = ((cx - ax) * (dy - cy) - (cy - ay) * (dx - cx)) / denom
        p = (ax + t * (bx - ax), ay + t * (by - ay))

        def halves(u: Point, v: Point) -> tuple[float, float]:
            t1 = float(abs(u[0] - p[0]) + abs(u[1] - p[1]))
            t2 = float(abs(v[0] - p[0]) + abs(v[1] - p[1]))
            total = t1 + t2
            return (0.5 * t2 / total, 0.5 * t1 / total) if total else (0.25, 0.25)

        return self._vertex_at(p, (a, b, c, d), halves(pts[a], pts[b]) + halves(pts[c], pts[d]))

    def _along(self, u: int, v: int, extra: list[int]) -> list[int]:
        """The distinct cut vertices of edge u -> v, in order from u."""
        pu, pv = self.points[u], self.points[v]
        axis = 0 if pu[0] != pv[0] else 1
        sign = 1 if pv[axis] > pu[axis] else -1
        return sorted(set(extra) - {u, v}, key=lambda k: sign * self.points[k][axis])

    # --- step 2: faces and winding numbers -------------------------------------------------------

    def region(self, edges: list[tuple[int, int]], rule: str) -> Region:
        """The region the directed edges cover under ``rule``, triangulated."""
        net = self.split(edges)
        pts = self.points
        # Half-edges (u, v) with their net multiplicity u -> v.
        multiplicity: dict[tuple[int, int], int] = {}
        outgoing: dict[int, list[int]] = {}
        for (u, v), w in net.items():
            multiplicity[(u, v)] = w
            multiplicity[(v, u)] = -w
            outgoing.setdefault(u, []).append(v)
            outgoing.setdefault(v, []).append(u)
        if not multiplicity:
            return Region()
        for u, targets in outgoing.items():
            targets.sort(key=cmp_to_key(_by_angle(pts[u], pts)))
        position = {(u, v): k for u, targets in outgoing.items() for k, v in enumerate(targets)}

        def following(u: int, v: int) -> tuple[int, int]:
            ring = outgoing[v]
            return v, ring[(position[(v, u)] - 1) % len(ring)]

        face_of: dict[tuple[int, int], int] = {}
        cycles: list[list[tuple[int, int]]] = []
        for start in multiplicity:
            if start in face_of:
                continue
            cycle = []
            h = start
            while h not in face_of:
                face_of[h] = len(cycles)
                cycle.append(h)
                h = following(*h)
            cycles.append(cycle)
        area = [_area2([pts[u] for u, _ in cycle]) for cycle in cycles]

        # Connected pieces, each with its outer cycle (the only one of negative area).
        piece = _pieces(list(outgoing), net)
        outer_of: dict[int, int] = {}
        for f, cycle in enumerate(cycles):
            if area[f] < 0:
                outer_of[piece[cycle[0][0]]] = f
        winding: dict[int, int] = {}
        lowest: dict[int, int] = {}
        for vertex in outgoing:
            k = piece[vertex]
            if k not in lowest or pts[vertex] < pts[lowest[k]]:
                lowest[k] = vertex
        for k, f in outer_of.items():
            p = pts[lowest[k]]
            base = sum(w * _crossing_number(p, pts[u], pts[v])
                       for (u, v), w in net.items() if piece[u] != k)
            winding[f] = base
            todo = [f]
            while todo:
                g = todo.pop()
                for u, v in cycles[g]:
                    other = face_of[(v, u)]
                    if other not in winding:
                        # The face on the left of (v, u) = the face on the left of (u, v) + mult(v, u).
                        winding[other] = winding[g] + multiplicity[(v, u)]
                        todo.append(other)

        inside = {f for f in range(len(cycles)) if area[f] > 0 and accepts(rule, winding.get(f, 0))}
        holes: dict[int, list[int]] = {f: [] for f in inside}
        for k, f in outer_of.items():
            p = pts[lowest[k]]
            container = None
            for g in range(len(cycles)):
                if area[g] <= 0 or piece[cycles[g][0][0]] == k:
                    continue
                if (container is None or area[g] < area[container]) and _crossing_number(
                        p, *[pts[u] for u, _ in cycles[g]]) != 0:
                    container = g
            if container in holes:
                holes[container].append(f)
                inside.add(f)  # the outer cycle of a piece inside an accepted face is part of that face

        result = Region()
        for f in sorted(holes):
            loops = [[u for u, _ in cycles[f]]] + [[u for u, _ in cycles[h]] for h in holes[f]]
            for tri in triangulate(pts, loops):
                result.triangles.append(tri)
                result.flags.append(tuple(  # type: ignore[arg-type]
                    face_of.get((tri[j], tri[(j + 1) % 3])) is not None
                    and face_of[(tri[(j + 1) % 3], tri[j])] not in inside
                    for j in range(3)))
        result.loops = _boundary_loops(pts, multiplicity, face_of, inside)
        return result


def _by_angle(origin: Point, pts: list[Point]) -> Callable[[int, int], int]:
    """Compare directions from ``origin`` counter-clockwise, starting at the positive s axis."""

    def half(k: int) -> int:
        (x, y), (ox, oy) = pts[k], origin
        return 0 if y > oy or (y == oy and x > ox) else 1

    def compare(i: int, j: int) -> int:
        hi, hj = half(i), half(j)
        if hi != hj:
            return hi - hj
        return -orient(origin, pts[i], pts[j])

    return compare


def _area2(ring: Sequence[Point]) -> Fraction:
    """Twice the signed area of a closed ring (positive counter-clockwise)."""
    exact = [(Fraction(x), Fraction(y)) for x, y in ring]
    total = Fraction(0)
    for k, (x0, y0) in enumerate(exact):
        x1, y1 = exact[(k + 1) % len(exact)]
        total += x0 * y1 - x1 * y0
    return total


def _crossing_number(p: Point, *ring: Point) -> int:
    """The winding number of closed ``ring`` (or of one directed edge, given two points, counted as
    its contribution) around ``p``, which lies on none of its edges."""
    count = 0
    closed = len(ring) > 2
    for k in range(len(ring) if closed else 1):
        a, b = ring[k], ring[(k + 1) % len(ring)]
        if a[1] <= p[1] < b[1] and orient(a, b, p) > 0:
            count += 1
        elif b[1] <= p[1] < a[1] and orient(a, b, p) < 0:
            count -= 1
    return count


def _pieces(vertices: list[int], net: dict[tuple[int, int], int]) -> dict[int, int]:
    """Connected pieces of the arrangement: vertex -> piece number (union-find)."""
    parent = {v: v for v in vertices}

    def root(v: int) -> int:
        while parent[v] != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v

    for u, v in net:
        parent[root(u)] = root(v)
    return {v: root(v) for v in vertices}


def _boundary_loops(pts: list[Point], multiplicity: dict[tuple[int, int], int],
                    face_of: dict[tuple[int, int], int], inside: set[int]) -> list[list[int]]:
    """The loops separating accepted from rejected faces, the region on their left."""
    boundary = {h for h in multiplicity if face_of[h] in inside and face_of[(h[1], h[0])] not in inside}
    outgoing: dict[int, list[int]] = {}
    for u, v in boundary:
        outgoing.setdefault(u, []).append(v)
        outgoing.setdefault(v, []).append(u)
    for u, targets in outgoing.items():
        targets.sort(key=cmp_to_key(_by_angle(pts[u], pts)))
    loops = []
    seen: set[tuple[int, int]] = set()
    for start in sorted(boundary):
        if start in seen:
            continue
        loop = []
        h = start
        while h not in seen:
            seen.add(h)
            loop.append(h[0])
            u, v = h
            ring = outgoing[v]
            k = ring.index(u)
            # Turn as far right as possible among boundary half-edges leaving v.
            for step in range(1, len(ring) + 1):
                candidate = (v, ring[(k - step) % len(ring)])
                if candidate in boundary:
                    h = candidate
                    break
        loops.append(loop)
    return loops


# --- step 3: triangulation ---------------------------------------------------------------------

def triangulate(pts: list[Point], loops: list[list[int]]) -> list[tuple[int, int, int]]:
    """Counter-clockwise triangles covering a face: ``loops[0]`` its outer boundary
    (counter-clockwise), the others its holes (clockwise). Ear clipping after bridging."""
    ring = list(loops[0])
    for hole in sorted(loops[1:], key=lambda h: max(pts[v] for v in h), reverse=True):
        ring = _bridge(pts, ring, hole, [h for h in loops[1:] if h is not hole])
    return _clip_ears(pts, ring)


def _segments_cross(p: Point, q: Point, r: Point, s: Point) -> bool:
    """Whether segments p-q and r-s meet anywhere other than at shared end points."""
    if {p, q} & {r, s}:
        shared = p if p in (r, s) else q
        far1 = q if shared == p else p
        far2 = s if shared == r else r
        return orient(shared, far1, far2) == 0 and (
            _between(shared, far1, far2) or _between(shared, far2, far1))
    o1, o2, o3, o4 = orient(p, q, r), orient(p, q, s), orient(r, s, p), orient(r, s, q)
    if o1 * o2 < 0 and o3 * o4 < 0:
        return True
    return any(o == 0 and _between(a, b, c) for o, a, b, c in
               ((o1, p, q, r), (o2, p, q, s), (o3, r, s, p), (o4, r, s, q)))


def _in_wedge(prev: Point, at: Point, nxt: Point, target: Point) -> bool:
    """Whether the direction at -> target lies inside the polygon's corner at ``at`` (interior on
    the left of prev -> at -> nxt)."""
    if orient(prev, at, nxt) >= 0:  # convex (or straight) corner
        return orient(at, nxt, target) > 0 and orient(prev, at, target) > 0
    return not (orient(at, nxt, target) <= 0 and orient(prev, at, target) <= 0)


def _bridge(pts: list[Point], ring: list[int], hole: list[int], others: list[list[int]]) -> list[int]:
    start = max(range(len(hole)), key=lambda k: pts[hole[k]])
    h = hole[start]
    ph = pts[h]
    edges = [(ring[k], ring[(k + 1) % len(ring)]) for k in range(len(ring))]
    edges += [(loop[k], loop[(k + 1) % len(loop)]) for loop in [hole, *others] for k in range(len(loop))]
    candidates = sorted(range(len(ring)),
                        key=lambda k: (pts[ring[k]][0] - ph[0]) ** 2 + (pts[ring[k]][1] - ph[1]) ** 2)
    chosen = candidates[0]
    for k in candidates:
        o = ring[k]
        po = pts[o]
        if po == ph:
            chosen = k
            break
        if not _in_wedge(pts[ring[k - 1]], po, pts[ring[(k + 1) % len(ring)]], ph):
            continue
        if any(_segments_cross(po, ph, pts[a], pts[b]) for a, b in edges):
            continue
        chosen = k
        break
    rotated = hole[start:] + hole[:start]
    return ring[:chosen + 1] + rotated + [h] + ring[chosen:]


def _clip_ears(pts: list[Point], ring: list[int]) -> list[tuple[int, int, int]]:
    triangles: list[tuple[int, int, int]] = []
    ring = list(ring)
    k = misses = 0
    while len(ring) > 3:
        n = len(ring)
        k %= n
        a, b, c = ring[k - 1], ring[k], ring[(k + 1) % n]
        pa, pb, pc = pts[a], pts[b], pts[c]
        turn = orient(pa, pb, pc)
        spike = turn == 0 and not _between(pa, pc, pb)
        if spike or (turn > 0 and _is_ear(pts, ring, k)):
            if turn > 0:
                triangles.append((a, b, c))
            # (A spike, where a bridge comes back, has no area: it is dropped. A straight corner
            # stays, for its vertex and its edges' flags, until a neighbour's ear takes it.)
            del ring[k]
            k = max(k - 1, 0)
            misses = 0
            continue
        k += 1
        misses += 1
        if misses > n:
            # No clean ear: touching loops can leave none. Clip the first convex corner so that
            # the loop ends.
            for k in range(n):
                a, b, c = ring[k - 1], ring[k], ring[(k + 1) % n]
                if orient(pts[a], pts[b], pts[c]) > 0:
                    triangles.append((a, b, c))
                    del ring[k]
                    break
            else:
                return triangles
            k = misses = 0
    if len(ring) == 3 and orient(*(pts[v] for v in ring)) > 0:
        triangles.append((ring[0], ring[1], ring[2]))
    return triangles


def _is_ear(pts: list[Point], ring: list[int], k: int) -> bool:
    """Whether the convex corner ``ring[k]`` can be cut off: no other vertex in the triangle, and
    the new diagonal crosses no edge (both needed once loops touch or are bridged)."""
    n = len(ring)
    a, b, c = ring[k - 1], ring[k], ring[(k + 1) % n]
    pa, pb, pc = pts[a], pts[b], pts[c]
    low_x, high_x = min(pa[0], pb[0], pc[0]), max(pa[0], pb[0], pc[0])
    low_y, high_y = min(pa[1], pb[1], pc[1]), max(pa[1], pb[1], pc[1])
    corners = {pa, pb, pc}
    for v in ring:
        pv = pts[v]
        if pv[0] < low_x or pv[0] > high_x or pv[1] < low_y or pv[1] > high_y or pv in corners:
            continue
        if orient(pa, pb, pv) >= 0 and orient(pb, pc, pv) >= 0 and orient(pc, pa, pv) >= 0:
            return False
    low_x, high_x = min(pa[0], pc[0]), max(pa[0], pc[0])
    low_y, high_y = min(pa[1], pc[1]), max(pa[1], pc[1])
    for m in range(n):
        p, q = pts[ring[m]], pts[ring[(m + 1) % n]]
        if max(p[0], q[0]) < low_x or min(p[0], q[0]) > high_x or max(p[1], q[1]) < low_y \
                or min(p[1], q[1]) > high_y:
            continue
        if _segments_cross(pa, pc, p, q):
            return False
    return True


def make_region(points: list[tuple[float, float]], contours: list[list[int]], rule: str,
                combine: Combine) -> tuple[Region, list[Point]]:
    """Edges of ``contours`` (vertex indices into ``points``) -> the region and the exact points
    (including the intersection vertices, whose indices ``combine`` returned)."""
    exact: list[Any] = [(float(s), float(t)) for s, t in points]
    arrangement = Arrangement(exact, combine)
    edges = [(c[k], c[(k + 1) % len(c)]) for c in contours if len(c) > 1 for k in range(len(c))]
    return arrangement.region(edges, rule), exact
