"""Mesa's side: vertex processing time of the scenes on llvmpipe (OSMesa), in a subprocess.

Run as ``PYOPENGL_PLATFORM=osmesa python -m fixedgl.bench.mesa COUNT REPEATS``: prints one
JSON object, scene name -> best seconds. Vertices go through client arrays and glDrawArrays(GL_POINTS) with
GL_RASTERIZER_DISCARD on, so only the fixed-function vertex program runs; glFinish waits for it.
"""

from __future__ import annotations

import json
import sys
import time


def main() -> int:
    import ctypes

    import OpenGL

    OpenGL.ERROR_CHECKING = False
    from OpenGL import GL as gl
    from OpenGL import osmesa

    from fixedgl.bench.scenes import SCENES, geometry

    count, repeats = int(sys.argv[1]), int(sys.argv[2])
    vertices, normals = geometry(count)
    context = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
    buffer = (ctypes.c_ubyte * (4 * 8 * 8))()
    results: dict[str, float] = {}
    try:
        assert osmesa.OSMesaMakeCurrent(context, buffer, gl.GL_UNSIGNED_BYTE, 8, 8)
        results["renderer"] = gl.glGetString(gl.GL_RENDERER).decode()  # type: ignore[assignment]
        for name, setup in SCENES.items():
            gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
            setup(gl)
            gl.glEnable(gl.GL_RASTERIZER_DISCARD)
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
            gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
            gl.glVertexPointer(3, gl.GL_FLOAT, 0, vertices)
            gl.glNormalPointer(gl.GL_FLOAT, 0, normals)
            gl.glDrawArrays(gl.GL_POINTS, 0, count)  # compile the vertex program first
            gl.glFinish()
            best = float("inf")
            for _ in range(repeats):
                start = time.perf_counter()
                gl.glDrawArrays(gl.GL_POINTS, 0, count)
                gl.glFinish()
                best = min(best, time.perf_counter() - start)
            results[name] = best
            gl.glDisable(gl.GL_RASTERIZER_DISCARD)
            gl.glPopAttrib()
    finally:
        osmesa.OSMesaDestroyContext(context)
    print(json.dumps(results))
    return 0


if __name__ == "__main__":
    sys.exit(main())
