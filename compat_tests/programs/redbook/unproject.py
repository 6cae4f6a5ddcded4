"""Red Book unproject.c: a mouse click is mapped back to object coordinates at the near and far
planes with gluUnProject (the window itself is only cleared)."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, w / h, 1.0, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def mouse(button, state, x, y):
    if button == GLUT_LEFT_BUTTON and state == GLUT_DOWN:
        viewport = glGetIntegerv(GL_VIEWPORT)
        mvmatrix = glGetDoublev(GL_MODELVIEW_MATRIX)
        projmatrix = glGetDoublev(GL_PROJECTION_MATRIX)
        # note viewport[3] is height of window in pixels
        realy = viewport[3] - y - 1
        print("Coordinates at cursor are (%4d, %4d)" % (x, realy))
        wx, wy, wz = gluUnProject(x, realy, 0.0, mvmatrix, projmatrix, viewport)
        print("World coords at z=0.0 are (%f, %f, %f)" % (wx, wy, wz))
        wx, wy, wz = gluUnProject(x, realy, 1.0, mvmatrix, projmatrix, viewport)
        print("World coords at z=1.0 are (%f, %f, %f)" % (wx, wy, wz))
    elif button == GLUT_RIGHT_BUTTON and state == GLUT_DOWN:
        sys.exit(0)


def keyboard(key, x, y):
    if key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(500, 500)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0].encode())
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMouseFunc(mouse)
glutMainLoop()
