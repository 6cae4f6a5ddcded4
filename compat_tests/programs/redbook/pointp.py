"""Red Book (OpenGL 1.4 edition) pointp.c: 250 smooth, blended points in a display list whose size
falls off with distance (glPointParameterfv GL_POINT_DISTANCE_ATTENUATION, a fade threshold).
The C program seeds rand() with 12345; the port seeds Python's generator with it."""
import random
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

psize = 7.0
pmax = [0.0, 0.0]
constant = [1.0, 0.0, 0.0]
linear = [0.0, 0.12, 0.0]
quadratic = [0.0, 0.0, 0.01]


def init():
    global pmax
    rand = random.Random(12345)
    glNewList(1, GL_COMPILE)
    glBegin(GL_POINTS)
    for _ in range(250):
        glColor3f(1.0, (rand.random() * 0.5) + 0.5, rand.random())
        # randomly generated vertices: -5 < x < 5;  -5 < y < 5;  -5 < z < -105
        glVertex3f((rand.random() * 10.0) - 5.0, (rand.random() * 10.0) - 5.0,
                   (rand.random() * 100.0) - 105.0)
    glEnd()
    glEndList()
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_POINT_SMOOTH)
    glEnable(GL_BLEND)
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    glPointSize(psize)
    pmax = glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE)
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, linear)
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 2.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glCallList(1)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(35.0, 1.0, 0.25, 200.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -10.0)


def keyboard(key, x, y):
    global psize
    attenuation = {b'c': constant, b'l': linear, b'q': quadratic}
    if key in attenuation:
        glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, attenuation[key])
    elif key == b'+':
        psize = min(psize + 1.0, pmax[1])
        glPointSize(psize)
    elif key == b'-':
        psize = max(psize - 1.0, 1.0)
        glPointSize(psize)
    elif key == b'\x1b':
        sys.exit(0)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH | GLUT_MULTISAMPLE)
glutInitWindowSize(500, 500)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0].encode())
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutMainLoop()
