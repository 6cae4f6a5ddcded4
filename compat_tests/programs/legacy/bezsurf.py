"""Red Book bezsurf.c: a bicubic Bézier patch drawn as a wireframe of glEvalCoord2f line strips
(glMap2f, glMapGrid2f)."""
from OpenGL.GL import *
from OpenGL.GLUT import *

CONTROL_POINTS = [
    [[-1.5, -1.5, 4.0], [-0.5, -1.5, 2.0], [0.5, -1.5, -1.0], [1.5, -1.5, 2.0]],
    [[-1.5, -0.5, 1.0], [-0.5, -0.5, 3.0], [0.5, -0.5, 0.0], [1.5, -0.5, -1.0]],
    [[-1.5, 0.5, 4.0], [-0.5, 0.5, 0.0], [0.5, 0.5, 3.0], [1.5, 0.5, 4.0]],
    [[-1.5, 1.5, -2.0], [-0.5, 1.5, -2.0], [0.5, 1.5, 0.0], [1.5, 1.5, -1.0]],
]


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glMap2f(GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, CONTROL_POINTS)
    glEnable(GL_MAP2_VERTEX_3)
    glMapGrid2f(20, 0.0, 1.0, 20, 0.0, 1.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_FLAT)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glPushMatrix()
    glRotatef(85.0, 1.0, 1.0, 1.0)
    for j in range(9):
        glBegin(GL_LINE_STRIP)
        for i in range(31):
            glEvalCoord2f(i / 30.0, j / 8.0)
        glEnd()
        glBegin(GL_LINE_STRIP)
        for i in range(31):
            glEvalCoord2f(j / 8.0, i / 30.0)
        glEnd()
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        glOrtho(-4.0, 4.0, -4.0 * h / w, 4.0 * h / w, -4.0, 4.0)
    else:
        glOrtho(-4.0 * w / h, 4.0 * w / h, -4.0, 4.0, -4.0, 4.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit()
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(300, 300)
glutCreateWindow(b"bezsurf")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
