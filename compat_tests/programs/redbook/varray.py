"""Red Book varray.c: six smooth-shaded triangles from a GL_INT vertex array and a float color
array with glDrawArrays; the mouse switches to glArrayElement / glDrawElements and 'i' to
glInterleavedArrays(GL_C3F_V3F)."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

POINTER = 1
INTERLEAVED = 2
DRAWARRAY = 1
ARRAYELEMENT = 2
DRAWELEMENTS = 3

setupMethod = POINTER
derefMethod = DRAWARRAY

vertices = np.array([25, 25, 100, 325, 175, 25, 175, 325, 250, 25, 325, 325], dtype=np.int32)
colors = np.array([1.0, 0.2, 0.2, 0.2, 0.2, 1.0, 0.8, 1.0, 0.2,
                   0.75, 0.75, 0.75, 0.35, 0.35, 0.35, 0.5, 0.5, 0.5], dtype=np.float32)
intertwined = np.array([1.0, 0.2, 1.0, 100.0, 100.0, 0.0,
                        1.0, 0.2, 0.2, 0.0, 200.0, 0.0,
                        1.0, 1.0, 0.2, 100.0, 300.0, 0.0,
                        0.2, 1.0, 0.2, 200.0, 300.0, 0.0,
                        0.2, 1.0, 1.0, 300.0, 200.0, 0.0,
                        0.2, 0.2, 1.0, 200.0, 100.0, 0.0], dtype=np.float32)


def setupPointers():
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(2, GL_INT, 0, vertices)
    glColorPointer(3, GL_FLOAT, 0, colors)


def setupInterleave():
    glInterleavedArrays(GL_C3F_V3F, 0, intertwined)


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    setupPointers()


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    if derefMethod == DRAWARRAY:
        glDrawArrays(GL_TRIANGLES, 0, 6)
    elif derefMethod == ARRAYELEMENT:
        glBegin(GL_TRIANGLES)
        glArrayElement(2)
        glArrayElement(3)
        glArrayElement(5)
        glEnd()
    elif derefMethod == DRAWELEMENTS:
        indices = np.array([0, 1, 3, 4], dtype=np.uint32)
        glDrawElements(GL_POLYGON, 4, GL_UNSIGNED_INT, indices)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, w, 0.0, h)


def mouse(button, state, x, y):
    global setupMethod, derefMethod
    if button == GLUT_LEFT_BUTTON and state == GLUT_DOWN:
        if setupMethod == POINTER:
            setupMethod = INTERLEAVED
            setupInterleave()
        elif setupMethod == INTERLEAVED:
            setupMethod = POINTER
            setupPointers()
        glutPostRedisplay()
    elif button in (GLUT_MIDDLE_BUTTON, GLUT_RIGHT_BUTTON) and state == GLUT_DOWN:
        derefMethod = {DRAWARRAY: ARRAYELEMENT, ARRAYELEMENT: DRAWELEMENTS,
                       DRAWELEMENTS: DRAWARRAY}[derefMethod]
        glutPostRedisplay()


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
glutMouseFunc(mouse)
glutKeyboardFunc(keyboard)
glutMainLoop()
