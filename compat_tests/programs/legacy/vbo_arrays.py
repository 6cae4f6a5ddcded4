"""``OpenGL.arrays.vbo``: interleaved position + color data in a VBO, drawn with
glVertexPointer / glColorPointer at offsets into it (``vbo``, ``vbo + 12``) and glDrawArrays;
smooth-shaded triangles, double-buffered."""
import numpy as np
from OpenGL.arrays import vbo
from OpenGL.GL import *
from OpenGL.GLUT import *

DATA = np.array([  # x, y, z, r, g, b
    [-0.9, -0.8, 0.0, 1.0, 0.0, 0.0],
    [0.1, -0.8, 0.0, 0.0, 1.0, 0.0],
    [-0.4, 0.6, 0.0, 0.0, 0.0, 1.0],
    [-0.1, -0.3, 0.0, 1.0, 1.0, 0.0],
    [0.9, -0.3, 0.0, 0.0, 1.0, 1.0],
    [0.4, 0.9, 0.0, 1.0, 0.0, 1.0],
], dtype=np.float32)
STRIDE = DATA.itemsize * DATA.shape[1]
buffer = None


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    buffer.bind()
    try:
        glEnableClientState(GL_VERTEX_ARRAY)
        glEnableClientState(GL_COLOR_ARRAY)
        glVertexPointer(3, GL_FLOAT, STRIDE, buffer)
        glColorPointer(3, GL_FLOAT, STRIDE, buffer + 12)
        glDrawArrays(GL_TRIANGLES, 0, len(DATA))
    finally:
        buffer.unbind()
        glDisableClientState(GL_VERTEX_ARRAY)
        glDisableClientState(GL_COLOR_ARRAY)
    glutSwapBuffers()


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(240, 240)
glutCreateWindow(b"vbo")
glClearColor(0.0, 0.0, 0.0, 1.0)
glShadeModel(GL_SMOOTH)
buffer = vbo.VBO(DATA)
glutDisplayFunc(display)
glutMainLoop()
