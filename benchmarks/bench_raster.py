"""Frame time of the software rasterizer: 20k lit, depth-tested triangles at 640x480.

A sphere of 20,000 triangles (100 slices x 100 stacks, one directional light with specular,
smooth shading, perspective, depth test) drawn with glDrawArrays into a 640x480 framebuffer:
clear, draw, read back. Prints the best and median frame time of a few runs and how it splits
between the geometry pipeline (the same draw with the rasterizer detached) and rasterization.
Optional: ``--texture`` adds a mipmapped texture, ``--culled`` enables back-face culling.
Run: ``python benchmarks/bench_raster.py [--texture] [--culled] [--repeats N]``.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

import fixedgl
import fixedgl.GL as gl
import fixedgl.GLU as glu

WIDTH, HEIGHT = 640, 480


def sphere_triangles(slices: int = 100, stacks: int = 100, radius: float = 1.8
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(N, 3) positions, normals and (N, 2) texture coordinates of 2 * slices * stacks triangles."""
    theta = np.linspace(0.0, 2 * np.pi, slices + 1)
    phi = np.linspace(0.0, np.pi, stacks + 1)
    t, p = np.meshgrid(theta, phi, indexing="xy")
    normals = np.stack([np.sin(p) * np.cos(t), np.sin(p) * np.sin(t), np.cos(p)], axis=-1)
    st = np.stack([t / (2 * np.pi), p / np.pi], axis=-1)
    a, b = normals[:-1, :-1], normals[:-1, 1:]
    c, d = normals[1:, :-1], normals[1:, 1:]
    sa, sb, sc, sd = st[:-1, :-1], st[:-1, 1:], st[1:, :-1], st[1:, 1:]
    tri_n = np.stack([a, c, b, b, c, d], axis=2).reshape(-1, 3)
    tri_st = np.stack([sa, sc, sb, sb, sc, sd], axis=2).reshape(-1, 2)
    return (tri_n * radius).astype(np.float32), tri_n.astype(np.float32), tri_st.astype(np.float32)


def setup(texture: bool, culled: bool) -> int:
    fixedgl.make_current(fixedgl.Context(WIDTH, HEIGHT))
    gl.glMatrixMode(gl.GL_PROJECTION)
    glu.gluPerspective(45.0, WIDTH / HEIGHT, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glTranslatef(0.0, 0.0, -5.0)
    gl.glRotatef(30.0, 1.0, 0.3, 0.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 40.0)
    if culled:
        gl.glEnable(gl.GL_CULL_FACE)
    positions, normals, st = sphere_triangles()
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, positions)
    gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
    if texture:
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
        i, j = np.indices((64, 64))
        image = np.where((((i // 8) + (j // 8)) % 2 == 0)[..., None], 230, 60).repeat(3, -1).astype(np.uint8)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 64, 64, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image)
        gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, st)
    return len(positions)


def frame(count: int) -> None:
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, count)
    gl.glReadPixels(0, 0, WIDTH, HEIGHT, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)


def timed(function, repeats: int) -> list[float]:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--texture", action="store_true", help="add a mipmapped texture")
    parser.add_argument("--culled", action="store_true", help="enable back-face culling")
    parser.add_argument("--repeats", type=int, default=7)
    args = parser.parse_args()
    count = setup(args.texture, args.culled)
    frame(count)  # warm-up (plan caches)
    frames = timed(lambda: frame(count), args.repeats)
    ctx = fixedgl.current_context()
    raster, ctx.raster = ctx.raster, None
    geometry = timed(lambda: gl.glDrawArrays(gl.GL_TRIANGLES, 0, count), args.repeats)
    ctx.raster = raster
    covered = int((raster.framebuffer.depth < (1 << 24) - 1).sum())
    print(f"{count // 3} lit triangles, {WIDTH}x{HEIGHT}, {covered} pixels covered"
          f"{', textured' if args.texture else ''}{', back faces culled' if args.culled else ''}")
    print(f"  frame (clear + draw + read)  best {min(frames) * 1e3:7.1f} ms   "
          f"median {statistics.median(frames) * 1e3:7.1f} ms")
    print(f"  of which geometry pipeline   best {min(geometry) * 1e3:7.1f} ms")


if __name__ == "__main__":
    main()
