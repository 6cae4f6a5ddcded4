"""An immediate-mode 100 x 100 grid of triangle strips, glColor3f / glNormal3f / glVertex3f per vertex."""

import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

N = 100
phase = 0.0


def init():
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_COLOR_MATERIAL)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.5, 1.0, 1.0, 0.0))


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(50.0, width / height, 0.1, 20.0)
    glMatrixMode(GL_MODELVIEW)


def height(x, y):
    return 0.1 * math.sin(6 * x + phase) * math.cos(6 * y)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0, -2.2, 1.6, 0, 0, 0, 0, 0, 1)
    step = 2.0 / N
    for i in range(N):
        x0, x1 = -1 + i * step, -1 + (i + 1) * step
        glBegin(GL_TRIANGLE_STRIP)
        for j in range(N + 1):
            y = -1 + j * step
            for x in (x0, x1):
                glColor3f(0.5 + 0.5 * x, 0.5 + 0.5 * y, 0.6)
                glNormal3f(0.0, 0.0, 1.0)
                glVertex3f(x, y, height(x, y))
        glEnd()
    glutSwapBuffers()


def idle():
    global phase
    phase += 0.1
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(640, 480)
glutCreateWindow(b"grid")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
