"""Reuse of unchanged work on a legacy-style frame loop: frame times with reuse on and off.

Every frame clears, loads the camera into the modelview, sets the eight lights' positions again
(in world space, after the camera, as legacy programs do) and calls the display lists of a lit
mesh, rendered into a software framebuffer. Scene (c) of the benchmarks: eight attenuated spot
lights, local viewer, two-sided. Three frame loops:

* ``static``: nothing changes from frame to frame (the lit colors can be reused);
* ``light moves``: one light orbits (everything is relit each frame);
* ``camera orbits``: the modelview changes each frame (lit again: the cost of checking).

and two lists: the mesh drawn with glDrawElements inside the list (the list keeps the vertices)
and the same mesh as glBegin/glEnd triangle strips (recorded as batches at glEndList).

Run: ``python benchmarks/bench_reuse.py [--vertices N] [--frames F] [--kernels fused|numpy]``.
Times are the best of F frames each way (after a warm-up frame; reuse off and on alternate frame
by frame); compare on against off, not the seconds across machines.
"""

from __future__ import annotations

import os

# numpy's OpenBLAS threads and numba's (the fused kernels) contend for the cores: the pipeline's
# small matrix products then take 40x longer in frames that ran a kernel, which would flatter
# reuse (a reused frame runs none). One BLAS thread keeps the comparison about lighting.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

import fixedgl  # noqa: E402
import fixedgl.GL as gl  # noqa: E402
from fixedgl.bench.scenes import eight_spots  # noqa: E402
from fixedgl.lighting.kernels import kernels_in_use, use_kernels  # noqa: E402
from fixedgl.pipeline import reuse  # noqa: E402


def torus(rings: int, sides: int) -> tuple[np.ndarray, np.ndarray]:
    """Positions and unit normals of a torus grid, (rings + 1) x (sides + 1) vertices."""
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, rings + 1), np.linspace(0, 2 * np.pi, sides + 1),
                       indexing="ij")
    normals = np.stack([np.cos(u) * np.cos(v), np.sin(u) * np.cos(v), np.sin(v)], -1)
    centers = np.stack([np.cos(u), np.sin(u), np.zeros_like(u)], -1)
    return (centers + 0.4 * normals).astype(np.float32), normals.astype(np.float32)


def grid_triangles(rings: int, sides: int) -> np.ndarray:
    i = (np.arange(rings)[:, None] * (sides + 1) + np.arange(sides)[None, :]).reshape(-1)
    cells = np.stack([i, i + sides + 1, i + 1, i + 1, i + sides + 1, i + sides + 2], -1)
    return cells.reshape(-1).astype(np.uint32)


def build_lists(vertices: int) -> dict[str, int]:
    """Display lists of the same torus: glDrawElements inside the list, and glBegin/glEnd strips."""
    sides = 200
    rings = max(1, round(vertices / (6 * sides)))  # glDrawElements draws 6 vertices per grid cell
    positions, normals = torus(rings, sides)
    flat_p, flat_n = positions.reshape(-1, 3), normals.reshape(-1, 3)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, flat_p)
    gl.glNormalPointer(gl.GL_FLOAT, 0, flat_n)
    triangles = grid_triangles(rings, sides)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glDrawElements(gl.GL_TRIANGLES, len(triangles), gl.GL_UNSIGNED_INT, triangles)
    gl.glEndList()
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    # The strips version: 2 vertices per grid cell, so 3x the rings for the same vertex count.
    strip_rings = max(1, round(vertices / (2 * (sides + 1))))
    positions, normals = torus(strip_rings, sides)
    gl.glNewList(2, gl.GL_COMPILE)
    for ring in range(strip_rings):
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for side in range(sides + 1):
            for r in (ring, ring + 1):
                gl.glNormal3f(*normals[r, side].tolist())
                gl.glVertex3f(*positions[r, side].tolist())
        gl.glEnd()
    gl.glEndList()
    return {f"glDrawElements, {len(triangles)} vertices": 1,
            f"{strip_rings} strips, {strip_rings * 2 * (sides + 1)} vertices": 2}


LIGHT_POSITIONS = [(3 * np.cos(2 * np.pi * i / 8), 3 * np.sin(2 * np.pi * i / 8), 2.0, 1.0) for i in range(8)]


def frame(mesh: int, case: str, t: int) -> None:
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0, 0, -4)
    gl.glRotatef(-60 + (3 * t if case == "camera orbits" else 0), 1, 0, 0)
    for i, position in enumerate(LIGHT_POSITIONS):
        if case == "light moves" and i == 0:
            angle = 0.1 * t
            position = (3 * np.cos(angle), 3 * np.sin(angle), 2.0, 1.0)
        gl.glLightfv(gl.GL_LIGHT0 + i, gl.GL_POSITION, position)
    gl.glCallList(mesh)


def time_frames(mesh: int, case: str, frames: int) -> tuple[float, float]:
    """The best frame time with reuse off and on; the two alternate frame by frame, so both see
    the same machine (it is shared: a best time is the least disturbed one)."""
    reuse.clear()
    reuse.enabled = True
    frame(mesh, case, 0)  # warm-up (and, with reuse, the first lighting)
    seconds: dict[bool, list[float]] = {False: [], True: []}
    for t in range(1, frames + 1):
        for reusing in (False, True):
            reuse.enabled = reusing
            start = time.perf_counter()
            frame(mesh, case, t)
            seconds[reusing].append(time.perf_counter() - start)
    reuse.enabled = True
    return min(seconds[False]), min(seconds[True])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--vertices", type=int, default=300_000, help="vertices lit per frame (per list)")
    parser.add_argument("--frames", type=int, default=5)
    parser.add_argument("--kernels", choices=("fused", "numpy"), default=None,
                        help="the float32 evaluator (default: fused where numba is installed)")
    parser.add_argument("--size", default="320x240", help="framebuffer WIDTHxHEIGHT")
    args = parser.parse_args()
    if args.kernels:
        use_kernels(args.kernels)
    width, height = (int(v) for v in args.size.split("x"))
    fixedgl.make_current(fixedgl.Context(width, height))
    gl.glViewport(0, 0, width, height)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glFrustum(-0.8, 0.8, -0.6, 0.6, 1.5, 20)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    eight_spots(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    start = time.perf_counter()
    meshes = build_lists(args.vertices)
    print(f"lists compiled in {time.perf_counter() - start:.1f} s; kernels: {kernels_in_use()}; "
          f"scene (c): 8 attenuated spots, local viewer, two-sided; {width}x{height} framebuffer")
    print(f"{'display list':<34}{'frame loop':<15}{'reuse off':>11}{'reuse on':>11}{'saving':>9}")
    for label, mesh in meshes.items():
        for case in ("static", "light moves", "camera orbits"):
            off, on = time_frames(mesh, case, args.frames)
            stats = reuse.REUSE_STATS
            print(f"{label:<34}{case:<15}{off * 1e3:8.1f} ms{on * 1e3:8.1f} ms{(1 - on / off) * 100:8.0f}%"
                  f"   (hits {stats.hits}, misses {stats.misses})")


if __name__ == "__main__":
    main()
