"""Red Book feedback.c: a lit line strip and two points drawn, then drawn again in feedback mode
(GL_3D_COLOR, with pass-through markers) and the feedback buffer printed.

The C display function ends without glFlush; the port flushes so that the frame is finished.
"""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *


def init():
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)


def drawGeometry(mode):
    glBegin(GL_LINE_STRIP)
    glNormal3f(0.0, 0.0, 1.0)
    glVertex3f(30.0, 30.0, 0.0)
    glVertex3f(50.0, 60.0, 0.0)
    glVertex3f(70.0, 40.0, 0.0)
    glEnd()
    if mode == GL_FEEDBACK:
        glPassThrough(1.0)
    glBegin(GL_POINTS)
    glVertex3f(-100.0, -100.0, -100.0)  # will be clipped
    glEnd()
    if mode == GL_FEEDBACK:
        glPassThrough(2.0)
    glBegin(GL_POINTS)
    glNormal3f(0.0, 0.0, 1.0)
    glVertex3f(50.0, 50.0, 0.0)
    glEnd()


def print3DcolorVertex(vertex):
    values = list(vertex.vertex) + list(vertex.color)
    print("  " + " ".join("%4.2f" % value for value in values))


def printBuffer(records):
    names = {GL_POINT_TOKEN: "GL_POINT_TOKEN", GL_LINE_TOKEN: "GL_LINE_TOKEN",
             GL_LINE_RESET_TOKEN: "GL_LINE_RESET_TOKEN"}
    for token, *rest in records:
        if token == GL_PASS_THROUGH_TOKEN:
            print("GL_PASS_THROUGH_TOKEN")
            print("  %4.2f" % rest[0])
        else:
            print(names.get(token, token))
            for vertex in rest:
                print3DcolorVertex(vertex)


def display():
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, 100.0, 0.0, 100.0, 0.0, 1.0)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT)
    drawGeometry(GL_RENDER)
    glFeedbackBuffer(1024, GL_3D_COLOR)
    glRenderMode(GL_FEEDBACK)
    drawGeometry(GL_FEEDBACK)
    records = glRenderMode(GL_RENDER)
    printBuffer(records)
    glFlush()


def keyboard(key, x, y):
    if key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(100, 100)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0].encode())
init()
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
