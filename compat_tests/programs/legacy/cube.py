"""Red Book cube.c, lit and solid: a flat-shaded rotated cube and a wire cube, double-buffered."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    glClearColor(0.2, 0.2, 0.3, 0.0)
    glShadeModel(GL_FLAT)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (2.0, 3.0, 4.0, 0.0))
    glEnable(GL_COLOR_MATERIAL)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glPushMatrix()
    glTranslatef(-0.8, 0.0, 0.0)
    glRotatef(30.0, 1.0, 1.0, 0.0)
    glColor3f(0.9, 0.5, 0.2)
    glutSolidCube(1.0)
    glPopMatrix()
    glPushMatrix()
    glTranslatef(1.0, 0.2, 0.0)
    glRotatef(-20.0, 0.0, 1.0, 0.0)
    glDisable(GL_LIGHTING)
    glColor3f(1.0, 1.0, 1.0)
    glutWireCube(1.0)
    glEnable(GL_LIGHTING)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(-1.0, 1.0, -1.0 * h / w, 1.0 * h / w, 1.5, 20.0)
    glMatrixMode(GL_MODELVIEW)


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(320, 240)
glutCreateWindow(b"cube")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
