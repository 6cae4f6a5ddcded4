"""Red Book aapoly.c: an antialiased cube (GL_POLYGON_SMOOTH with GL_SRC_ALPHA_SATURATE blending),
drawn from vertex and color arrays with glDrawElements."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

polySmooth = True

NFACE = 6
NVERT = 8


def init():
    glCullFace(GL_BACK)
    glEnable(GL_CULL_FACE)
    glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE)
    glClearColor(0.0, 0.0, 0.0, 0.0)


def drawCube(x0, x1, y0, y1, z0, z1):
    v = np.zeros((8, 3), dtype=np.float32)
    c = np.array([[0.0, 0.0, 0.0, 1.0], [1.0, 0.0, 0.0, 1.0],
                  [0.0, 1.0, 0.0, 1.0], [1.0, 1.0, 0.0, 1.0],
                  [0.0, 0.0, 1.0, 1.0], [1.0, 0.0, 1.0, 1.0],
                  [0.0, 1.0, 1.0, 1.0], [1.0, 1.0, 1.0, 1.0]], dtype=np.float32)
    # indices of front, top, left, bottom, right, back faces
    indices = np.array([[4, 5, 6, 7], [2, 3, 7, 6], [0, 4, 7, 3],
                        [0, 1, 5, 4], [1, 5, 6, 2], [0, 3, 2, 1]], dtype=np.uint8)
    v[[0, 3, 4, 7], 0] = x0
    v[[1, 2, 5, 6], 0] = x1
    v[[0, 1, 4, 5], 1] = y0
    v[[2, 3, 6, 7], 1] = y1
    v[[0, 1, 2, 3], 2] = z0
    v[[4, 5, 6, 7], 2] = z1
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, v)
    glColorPointer(4, GL_FLOAT, 0, c)
    glDrawElements(GL_QUADS, NFACE * 4, GL_UNSIGNED_BYTE, indices)
    glDisableClientState(GL_VERTEX_ARRAY)
    glDisableClientState(GL_COLOR_ARRAY)


def display():
    if polySmooth:
        glClear(GL_COLOR_BUFFER_BIT)
        glEnable(GL_BLEND)
        glEnable(GL_POLYGON_SMOOTH)
        glDisable(GL_DEPTH_TEST)
    else:
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glDisable(GL_BLEND)
        glDisable(GL_POLYGON_SMOOTH)
        glEnable(GL_DEPTH_TEST)
    glPushMatrix()
    glTranslatef(0.0, 0.0, -8.0)
    glRotatef(30.0, 1.0, 0.0, 0.0)
    glRotatef(60.0, 0.0, 1.0, 0.0)
    drawCube(-0.5, 0.5, -0.5, 0.5, -0.5, 0.5)
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(30.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global polySmooth
    if key in (b't', b'T'):
        polySmooth = not polySmooth
        glutPostRedisplay()
    elif key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ALPHA | GLUT_DEPTH)
glutInitWindowSize(200, 200)
glutCreateWindow(sys.argv[0].encode())
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutMainLoop()
