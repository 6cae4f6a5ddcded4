"""Red Book bezcurve.c: a cubic Bézier curve (glMap1f, glEvalCoord1f in a line strip) and its
control points."""
from OpenGL.GL import *
from OpenGL.GLUT import *

CONTROL_POINTS = [[-4.0, -4.0, 0.0], [-2.0, 4.0, 0.0], [2.0, -4.0, 0.0], [4.0, 4.0, 0.0]]


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)
    glMap1f(GL_MAP1_VERTEX_3, 0.0, 1.0, CONTROL_POINTS)
    glEnable(GL_MAP1_VERTEX_3)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glBegin(GL_LINE_STRIP)
    for i in range(31):
        glEvalCoord1f(i / 30.0)
    glEnd()
    glPointSize(5.0)
    glColor3f(1.0, 1.0, 0.0)
    glBegin(GL_POINTS)
    for point in CONTROL_POINTS:
        glVertex3fv(point)
    glEnd()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-5.0, 5.0, -5.0 * h / w, 5.0 * h / w, -5.0, 5.0)
    else:
        glOrtho(-5.0 * w / h, 5.0 * w / h, -5.0, 5.0, -5.0, 5.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit()
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(300, 300)
glutCreateWindow(b"bezcurve")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
