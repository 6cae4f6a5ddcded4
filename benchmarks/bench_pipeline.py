"""Cost of the geometry pipeline against the lighting evaluator alone, on 1M vertices.

Issue 3's bound: glDrawArrays of N vertices costs at most twice ``fixedgl.light`` on the same
vertices (no per-vertex Python). Run: ``python benchmarks/bench_pipeline.py [N]``. Times are the
best of a few runs on this machine; compare the ratios, not the seconds.
"""

from __future__ import annotations

import sys
import time

import numpy as np

import fixedgl
import fixedgl.GL as gl
from fixedgl.demos import lecture_state


def best_of(function, repeats: int = 3) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return min(times)


def main(count: int = 999_999) -> None:
    ctx = fixedgl.Context()
    ctx.raster = None  # the geometry pipeline only (benchmarks/bench_raster.py times rasterizing)
    fixedgl.make_current(ctx)
    lecture_state()
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-2, 2, -2, 2, -10, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    rng = np.random.default_rng(0)
    vertices = rng.uniform(-1, 1, (count, 3)).astype(np.float32)
    normals = rng.normal(size=(count, 3)).astype(np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, vertices)
    gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
    light = best_of(lambda: fixedgl.light(vertices, normals))
    print(f"{count} vertices, lecture state (local light, local viewer, shininess 50)")
    print(f"  fixedgl.light             {light * 1e3:8.1f} ms   1.00x")
    for name, mode in (("points", gl.GL_POINTS), ("lines", gl.GL_LINES), ("triangles", gl.GL_TRIANGLES),
                       ("triangle strip", gl.GL_TRIANGLE_STRIP), ("quads", gl.GL_QUADS)):
        seconds = best_of(lambda mode=mode: gl.glDrawArrays(mode, 0, count))
        print(f"  glDrawArrays {name:<13}{seconds * 1e3:8.1f} ms   {seconds / light:.2f}x")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 999_999)
