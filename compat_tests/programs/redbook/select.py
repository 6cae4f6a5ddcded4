"""Red Book select.c: four triangles and a wire view volume drawn in perspective, then the triangles
drawn again in GL_SELECT mode with names and the hit records printed."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

BUFSIZE = 512


def drawTriangle(x1, y1, x2, y2, x3, y3, z):
    glBegin(GL_TRIANGLES)
    glVertex3f(x1, y1, z)
    glVertex3f(x2, y2, z)
    glVertex3f(x3, y3, z)
    glEnd()


def drawViewVolume(x1, x2, y1, y2, z1, z2):
    glColor3f(1.0, 1.0, 1.0)
    glBegin(GL_LINE_LOOP)
    glVertex3f(x1, y1, -z1)
    glVertex3f(x2, y1, -z1)
    glVertex3f(x2, y2, -z1)
    glVertex3f(x1, y2, -z1)
    glEnd()
    glBegin(GL_LINE_LOOP)
    glVertex3f(x1, y1, -z2)
    glVertex3f(x2, y1, -z2)
    glVertex3f(x2, y2, -z2)
    glVertex3f(x1, y2, -z2)
    glEnd()
    glBegin(GL_LINES)  # 4 lines
    glVertex3f(x1, y1, -z1)
    glVertex3f(x1, y1, -z2)
    glVertex3f(x1, y2, -z1)
    glVertex3f(x1, y2, -z2)
    glVertex3f(x2, y1, -z1)
    glVertex3f(x2, y1, -z2)
    glVertex3f(x2, y2, -z1)
    glVertex3f(x2, y2, -z2)
    glEnd()


def drawScene():
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, 4.0 / 3.0, 1.0, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(7.5, 7.5, 12.5, 2.5, 2.5, -5.0, 0.0, 1.0, 0.0)
    glColor3f(0.0, 1.0, 0.0)  # green triangle
    drawTriangle(2.0, 2.0, 3.0, 2.0, 2.5, 3.0, -5.0)
    glColor3f(1.0, 0.0, 0.0)  # red triangle
    drawTriangle(2.0, 7.0, 3.0, 7.0, 2.5, 8.0, -5.0)
    glColor3f(1.0, 1.0, 0.0)  # yellow triangles
    drawTriangle(2.0, 2.0, 3.0, 2.0, 2.5, 3.0, 0.0)
    drawTriangle(2.0, 2.0, 3.0, 2.0, 2.5, 3.0, -10.0)
    drawViewVolume(0.0, 5.0, 0.0, 5.0, 0.0, 10.0)


def processHits(hits):
    print("hits = %d" % len(hits))
    for near, far, names in hits:
        print(" number of names for hit = %d" % len(names))
        print("  z1 is %g; z2 is %g" % (near, far))
        print("   the name is " + " ".join("%d" % name for name in names))


def selectObjects():
    glSelectBuffer(BUFSIZE)
    glRenderMode(GL_SELECT)
    glInitNames()
    glPushName(0)
    glPushMatrix()
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(0.0, 5.0, 0.0, 5.0, 0.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glLoadName(1)
    drawTriangle(2.0, 2.0, 3.0, 2.0, 2.5, 3.0, -5.0)
    glLoadName(2)
    drawTriangle(2.0, 7.0, 3.0, 7.0, 2.5, 8.0, -5.0)
    glLoadName(3)
    drawTriangle(2.0, 2.0, 3.0, 2.0, 2.5, 3.0, 0.0)
    drawTriangle(2.0, 2.0, 3.0, 2.0, 2.5, 3.0, -10.0)
    glPopMatrix()
    glFlush()
    hits = glRenderMode(GL_RENDER)
    processHits(hits)


def init():
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_FLAT)


def display():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    drawScene()
    selectObjects()
    glFlush()


def keyboard(key, x, y):
    if key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(200, 200)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0].encode())
init()
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
