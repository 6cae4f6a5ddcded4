"""Red Book aargb.c: two antialiased lines (GL_LINE_SMOOTH, blending), rotated with 'r'."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

rotAngle = 0.0


def init():
    values = glGetFloatv(GL_LINE_WIDTH_GRANULARITY)
    print("GL_LINE_WIDTH_GRANULARITY value is %3.1f" % values)
    values = glGetFloatv(GL_LINE_WIDTH_RANGE)
    print("GL_LINE_WIDTH_RANGE values are %3.1f %3.1f" % (values[0], values[1]))
    glEnable(GL_LINE_SMOOTH)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE)
    glLineWidth(1.5)
    glClearColor(0.0, 0.0, 0.0, 0.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(0.0, 1.0, 0.0)
    glPushMatrix()
    glRotatef(-rotAngle, 0.0, 0.0, 0.1)
    glBegin(GL_LINES)
    glVertex2f(-0.5, 0.5)
    glVertex2f(0.5, -0.5)
    glEnd()
    glPopMatrix()
    glColor3f(0.0, 0.0, 1.0)
    glPushMatrix()
    glRotatef(rotAngle, 0.0, 0.0, 0.1)
    glBegin(GL_LINES)
    glVertex2f(0.5, 0.5)
    glVertex2f(-0.5, -0.5)
    glEnd()
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        gluOrtho2D(-1.0, 1.0, -1.0 * h / w, 1.0 * h / w)
    else:
        gluOrtho2D(-1.0 * w / h, 1.0 * w / h, -1.0, 1.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global rotAngle
    if key in (b'r', b'R'):
        rotAngle += 20.0
        if rotAngle >= 360.0:
            rotAngle = 0.0
        glutPostRedisplay()
    elif key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(200, 200)
glutCreateWindow(b"aargb")
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutMainLoop()
