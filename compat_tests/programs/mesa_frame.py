"""Run a legacy PyOpenGL/GLUT program on real Mesa + freeglut and save its first frame.

Usage: ``python mesa_frame.py PROGRAM.py OUT.png [FRAMES]`` with DISPLAY set (Xvfb). The
program runs unmodified; glutSwapBuffers and glFlush are wrapped to read the back (or front)
buffer with glReadPixels at the FRAMES-th finished frame, write the PNG and exit.
"""

from __future__ import annotations

import os
import runpy
import sys

import OpenGL

OpenGL.ERROR_CHECKING = False  # as a program would see it; errors do not matter here
import numpy as np  # noqa: E402
from OpenGL import GL, GLUT  # noqa: E402
from PIL import Image  # noqa: E402


def main() -> int:
    program, out = sys.argv[1], sys.argv[2]
    wanted = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    finished = [0]
    real_swap, real_flush = GLUT.glutSwapBuffers, GL.glFlush

    def capture(read_buffer: int) -> None:
        finished[0] += 1
        if finished[0] < wanted:
            return
        viewport = GL.glGetIntegerv(GL.GL_VIEWPORT)
        width = GLUT.glutGet(GLUT.GLUT_WINDOW_WIDTH) or int(viewport[2])
        height = GLUT.glutGet(GLUT.GLUT_WINDOW_HEIGHT) or int(viewport[3])
        GL.glReadBuffer(read_buffer)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        data = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        pixels = np.frombuffer(data, dtype=np.uint8).reshape(height, width, 4)[::-1]
        Image.fromarray(pixels).save(out)
        os._exit(0)  # leave at once: freeglut's loop would keep the context alive

    def swap() -> None:
        capture(GL.GL_BACK)
        real_swap()

    def flush() -> None:
        real_flush()
        capture(GL.GL_FRONT)

    GLUT.glutSwapBuffers = swap
    GL.glFlush = flush
    sys.argv = [program, *sys.argv[4:]]
    runpy.run_path(program, run_name="__main__")
    print("the program ended without a frame", file=sys.stderr)
    return 4


if __name__ == "__main__":
    sys.exit(main())
