"""Red Book (OpenGL 1.4 edition) fogcoord.c: a triangle whose fog comes from explicit fog
coordinates (glFogCoordf, GL_FOG_COORDINATE_SOURCE = GL_FOG_COORDINATE) in GL_EXP fog."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

f1 = f2 = f3 = 0.0


def init():
    global f1, f2, f3
    fogColor = [0.0, 0.25, 0.25, 1.0]
    f1 = 1.0
    f2 = 5.0
    f3 = 10.0
    glEnable(GL_FOG)
    glFogi(GL_FOG_MODE, GL_EXP)
    glFogfv(GL_FOG_COLOR, fogColor)
    glFogf(GL_FOG_DENSITY, 0.25)
    glHint(GL_FOG_HINT, GL_DONT_CARE)
    glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE)
    glClearColor(0.0, 0.25, 0.25, 1.0)  # fog color


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glColor3f(1.0, 0.75, 0.0)
    glBegin(GL_TRIANGLES)
    glFogCoordf(f1)
    glVertex3f(2.0, -2.0, 0.0)
    glFogCoordf(f2)
    glVertex3f(-2.0, 0.0, -5.0)
    glFogCoordf(f3)
    glVertex3f(0.0, 2.0, -10.0)
    glEnd()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, 1.0, 0.25, 25.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)


def keyboard(key, x, y):
    global f1, f2, f3
    if key == b'c':
        glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH)
    elif key == b'C':
        glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE)
    elif key == b'1':
        f1 = f1 + 0.25
    elif key == b'2':
        f2 = f2 + 0.25
    elif key == b'3':
        f3 = f3 + 0.25
    elif key == b'\x1b':
        sys.exit(0)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(500, 500)
glutCreateWindow(sys.argv[0].encode())
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutMainLoop()
