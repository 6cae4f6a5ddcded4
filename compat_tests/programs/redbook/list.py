"""Red Book list.c: a display list holding a color, a triangle and a translation, called ten
times; the line drawn afterwards is red and translated (the list changed the state)."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

listName = 0


def init():
    global listName
    listName = glGenLists(1)
    glNewList(listName, GL_COMPILE)
    glColor3f(1.0, 0.0, 0.0)  # current color red
    glBegin(GL_TRIANGLES)
    glVertex2f(0.0, 0.0)
    glVertex2f(1.0, 0.0)
    glVertex2f(0.0, 1.0)
    glEnd()
    glTranslatef(1.5, 0.0, 0.0)  # move position
    glEndList()
    glShadeModel(GL_FLAT)


def drawLine():
    glBegin(GL_LINES)
    glVertex2f(0.0, 0.5)
    glVertex2f(15.0, 0.5)
    glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(0.0, 1.0, 0.0)  # current color green
    for _ in range(10):  # draw 10 triangles
        glCallList(listName)
    drawLine()  # is this line green?  NO!  where is the line drawn?
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        gluOrtho2D(0.0, 2.0, -0.5 * h / w, 1.5 * h / w)
    else:
        gluOrtho2D(0.0, 2.0 * w / h, -0.5, 1.5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    if key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(650, 50)
glutCreateWindow(sys.argv[0].encode())
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutMainLoop()
