"""Red Book picksquare.c: a 3x3 board of colored squares (glRecti); clicking a square picks it
with a two-level name stack and changes its blue component."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

BUFSIZE = 512
board = [[0] * 3 for _ in range(3)]  # amount of color for each square


def init():
    for i in range(3):
        for j in range(3):
            board[i][j] = 0
    glClearColor(0.0, 0.0, 0.0, 0.0)


def drawSquares(mode):
    for i in range(3):
        if mode == GL_SELECT:
            glLoadName(i)
        for j in range(3):
            if mode == GL_SELECT:
                glPushName(j)
            glColor3f(i / 3.0, j / 3.0, board[i][j] / 3.0)
            glRecti(i, j, i + 1, j + 1)
            if mode == GL_SELECT:
                glPopName()


def processHits(hits):
    print("hits = %d" % len(hits))
    for record in hits:
        print(" number of names for this hit = %d" % len(record.names))
        print("  z1 is %g; z2 is %g" % (record.near, record.far))
        if len(record.names) >= 2:
            ii, jj = record.names[0], record.names[1]
            print("   names are %d %d" % (ii, jj))
            board[ii][jj] = (board[ii][jj] + 1) % 3


def pickSquares(button, state, x, y):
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
    gluOrtho2D(0.0, 3.0, 0.0, 3.0)
    drawSquares(GL_SELECT)
    glMatrixMode(GL_PROJECTION)
    glPopMatrix()
    glFlush()
    hits = glRenderMode(GL_RENDER)
    processHits(hits)
    glutPostRedisplay()


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    drawSquares(GL_RENDER)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, 3.0, 0.0, 3.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    if key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(100, 100)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0].encode())
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMouseFunc(pickSquares)
glutKeyboardFunc(keyboard)
glutMainLoop()
