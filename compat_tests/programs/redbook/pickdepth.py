"""Red Book pickdepth.c: three overlapping colored rectangles at different depths; a left click
picks with gluPickMatrix in GL_SELECT mode and prints the hit records with their depths."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

BUFSIZE = 512


def myinit():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_FLAT)
    glDepthRange(0.0, 1.0)  # The default z mapping


def drawRects(mode):
    if mode == GL_SELECT:
        glLoadName(1)
    glBegin(GL_QUADS)
    glColor3f(1.0, 1.0, 0.0)
    glVertex3i(2, 0, 0)
    glVertex3i(2, 6, 0)
    glVertex3i(6, 6, 0)
    glVertex3i(6, 0, 0)
    glEnd()
    if mode == GL_SELECT:
        glLoadName(2)
    glBegin(GL_QUADS)
    glColor3f(0.0, 1.0, 1.0)
    glVertex3i(3, 2, -1)
    glVertex3i(3, 8, -1)
    glVertex3i(8, 8, -1)
    glVertex3i(8, 2, -1)
    glEnd()
    if mode == GL_SELECT:
        glLoadName(3)
    glBegin(GL_QUADS)
    glColor3f(1.0, 0.0, 1.0)
    glVertex3i(0, 2, -2)
    glVertex3i(0, 7, -2)
    glVertex3i(5, 7, -2)
    glVertex3i(5, 2, -2)
    glEnd()


def processHits(hits):
    print("hits = %d" % len(hits))
    for record in hits:
        print(" number of names for hit = %d" % len(record.names))
        print("  z1 is %g; z2 is %g" % (record.near, record.far))
        print("   names are " + " ".join("%d" % name for name in record.names))


def pickRects(button, state, x, y):
    if button != GLUT_LEFT_BUTTON or state != GLUT_DOWN:
        return
    viewport = glGetIntegerv(GL_VIEWPORT)
    glSelectBuffer(BUFSIZE)
    glRenderMode(GL_SELECT)
    glInitNames()
    glPushName(0)
    glMatrixMode(GL_PROJECTION)
    glPushMatrix()
    glLoadIdentity()
    # create 5x5 pixel picking region near cursor location
    gluPickMatrix(x, viewport[3] - y, 5.0, 5.0, viewport)
    glOrtho(0.0, 8.0, 0.0, 8.0, -0.5, 2.5)
    drawRects(GL_SELECT)
    glPopMatrix()
    glFlush()
    hits = glRenderMode(GL_RENDER)
    processHits(hits)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    drawRects(GL_RENDER)
    glFlush()


def myReshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, 8.0, 0.0, 8.0, -0.5, 2.5)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    if key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(100, 100)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0].encode())
myinit()
glutReshapeFunc(myReshape)
glutDisplayFunc(display)
glutMouseFunc(pickRects)
glutKeyboardFunc(keyboard)
glutMainLoop()
