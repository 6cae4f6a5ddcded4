"""Red Book torus.c: a torus compiled into a display list once, called each frame, rotated."""
import math

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

the_torus = 0


def torus(numc, numt):
    two_pi = 2 * math.pi
    for i in range(numc):
        glBegin(GL_QUAD_STRIP)
        for j in range(numt + 1):
            for k in (1, 0):
                s = (i + k) % numc + 0.5
                t = j % numt
                x = (1 + 0.1 * math.cos(s * two_pi / numc)) * math.cos(t * two_pi / numt)
                y = (1 + 0.1 * math.cos(s * two_pi / numc)) * math.sin(t * two_pi / numt)
                z = 0.1 * math.sin(s * two_pi / numc)
                glVertex3f(x, y, z)
        glEnd()


def init():
    global the_torus
    the_torus = glGenLists(1)
    glNewList(the_torus, GL_COMPILE)
    torus(8, 25)
    glEndList()
    glShadeModel(GL_FLAT)
    glClearColor(0.0, 0.0, 0.0, 0.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glCallList(the_torus)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(30, w / h, 1.0, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 0, 10, 0, 0, 0, 0, 1, 0)
    glRotatef(30.0, 1.0, 0.0, 0.0)


glutInit()
glutInitWindowSize(200, 200)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutCreateWindow(b"torus")
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()
