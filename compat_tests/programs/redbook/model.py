"""Red Book model.c: a triangle outline drawn plain, then translated, scaled and rotated with a
different line stipple each time (glLoadIdentity between)."""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)


def draw_triangle():
    glBegin(GL_LINE_LOOP)
    glVertex2f(0.0, 25.0)
    glVertex2f(25.0, -25.0)
    glVertex2f(-25.0, -25.0)
    glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glLoadIdentity()
    glColor3f(1.0, 1.0, 1.0)
    draw_triangle()
    glEnable(GL_LINE_STIPPLE)
    glLineStipple(1, 0xF0F0)
    glLoadIdentity()
    glTranslatef(-20.0, 0.0, 0.0)
    draw_triangle()
    glLineStipple(1, 0xF00F)
    glLoadIdentity()
    glScalef(1.5, 0.5, 1.0)
    draw_triangle()
    glLineStipple(1, 0x8888)
    glLoadIdentity()
    glRotatef(90.0, 0.0, 0.0, 1.0)
    draw_triangle()
    glDisable(GL_LINE_STIPPLE)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-50.0, 50.0, -50.0 * h / w, 50.0 * h / w, -1.0, 1.0)
    else:
        glOrtho(-50.0 * w / h, 50.0 * w / h, -50.0, 50.0, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)


def keyboard(key, x, y):
    if key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(500, 500)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0].encode())
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
