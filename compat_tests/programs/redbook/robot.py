"""Red Book robot.c: a robot arm of two wire boxes, rotated at the shoulder and elbow
('s' / 'e' turn them), double-buffered."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

shoulder = 0
elbow = 0


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(-1.0, 0.0, 0.0)
    glRotatef(shoulder, 0.0, 0.0, 1.0)
    glTranslatef(1.0, 0.0, 0.0)
    glPushMatrix()
    glScalef(2.0, 0.4, 1.0)
    glutWireCube(1.0)
    glPopMatrix()
    glTranslatef(1.0, 0.0, 0.0)
    glRotatef(elbow, 0.0, 0.0, 1.0)
    glTranslatef(1.0, 0.0, 0.0)
    glPushMatrix()
    glScalef(2.0, 0.4, 1.0)
    glutWireCube(1.0)
    glPopMatrix()
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(65.0, w / h, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)


def keyboard(key, x, y):
    global shoulder, elbow
    if key == b's':
        shoulder = (shoulder + 5) % 360
    elif key == b'S':
        shoulder = (shoulder - 5) % 360
    elif key == b'e':
        elbow = (elbow + 5) % 360
    elif key == b'E':
        elbow = (elbow - 5) % 360
    elif key == b'\x1b':
        sys.exit(0)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(500, 500)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0].encode())
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
