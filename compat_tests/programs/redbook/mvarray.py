"""Red Book (OpenGL 1.4 edition) mvarray.c: two line strips from one GL_INT vertex array drawn by a
single glMultiDrawElements call (two GL_UNSIGNED_BYTE index lists)."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

vertices = np.array([25, 25, 75, 75, 100, 125, 150, 75, 200, 175, 250, 150, 300, 125, 100, 200,
                     150, 250, 200, 225, 250, 300, 300, 250], dtype=np.int32)
oneIndices = np.array([0, 1, 2, 3, 4, 5, 6], dtype=np.uint8)
twoIndices = np.array([1, 7, 8, 9, 10, 11], dtype=np.uint8)


def setupPointer():
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(2, GL_INT, 0, vertices)


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    setupPointer()


def display():
    count = np.array([7, 6], dtype=np.int32)
    indices = np.array([oneIndices.ctypes.data, twoIndices.ctypes.data], dtype=np.uintp)
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glMultiDrawElements(GL_LINE_STRIP, count, GL_UNSIGNED_BYTE, indices, 2)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, w, 0.0, h)


def keyboard(key, x, y):
    if key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(350, 350)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0].encode())
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
