"""Red Book dof.c: depth of field: five teapots (ruby, gold, silver, emerald, cyan), the eye
jittered around a focal plane and eight frames averaged in the accumulation buffer."""
import sys

from jitter import accPerspective, j8
from OpenGL.GL import *
from OpenGL.GLUT import *

teapotList = 0


def init():
    global teapotList
    ambient = [0.0, 0.0, 0.0, 1.0]
    diffuse = [1.0, 1.0, 1.0, 1.0]
    position = [0.0, 3.0, 3.0, 0.0]
    lmodel_ambient = [0.2, 0.2, 0.2, 1.0]
    local_view = [0.0]
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse)
    glLightfv(GL_LIGHT0, GL_POSITION, position)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient)
    glLightModelfv(GL_LIGHT_MODEL_LOCAL_VIEWER, local_view)
    glFrontFace(GL_CW)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    glEnable(GL_DEPTH_TEST)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearAccum(0.0, 0.0, 0.0, 0.0)
    # make teapot display list
    teapotList = glGenLists(1)
    glNewList(teapotList, GL_COMPILE)
    glutSolidTeapot(0.5)
    glEndList()


def renderTeapot(x, y, z, ambr, ambg, ambb, difr, difg, difb, specr, specg, specb, shine):
    glPushMatrix()
    glTranslatef(x, y, z)
    glMaterialfv(GL_FRONT, GL_AMBIENT, [ambr, ambg, ambb, 1.0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [difr, difg, difb, 1.0])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [specr, specg, specb, 1.0])
    glMaterialf(GL_FRONT, GL_SHININESS, shine * 128.0)
    glCallList(teapotList)
    glPopMatrix()


def display():
    viewport = glGetIntegerv(GL_VIEWPORT)
    glClear(GL_ACCUM_BUFFER_BIT)
    for jitter in range(8):
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        accPerspective(45.0, viewport[2] / viewport[3], 1.0, 15.0, 0.0, 0.0,
                       0.33 * j8[jitter][0], 0.33 * j8[jitter][1], 5.0)
        # ruby, gold, silver, emerald, and cyan teapots
        renderTeapot(-1.1, -0.5, -4.5, 0.1745, 0.01175, 0.01175, 0.61424, 0.04136, 0.04136,
                     0.727811, 0.626959, 0.626959, 0.6)
        renderTeapot(-0.5, -0.5, -5.0, 0.24725, 0.1995, 0.0745, 0.75164, 0.60648, 0.22648,
                     0.628281, 0.555802, 0.366065, 0.4)
        renderTeapot(0.2, -0.5, -5.5, 0.19225, 0.19225, 0.19225, 0.50754, 0.50754, 0.50754,
                     0.508273, 0.508273, 0.508273, 0.4)
        renderTeapot(1.0, -0.5, -6.0, 0.0215, 0.1745, 0.0215, 0.07568, 0.61424, 0.07568,
                     0.633, 0.727811, 0.633, 0.6)
        renderTeapot(1.8, -0.5, -6.5, 0.0, 0.1, 0.06, 0.0, 0.50980392, 0.50980392,
                     0.50196078, 0.50196078, 0.50196078, .25)
        glAccum(GL_ACCUM, 0.125)
    glAccum(GL_RETURN, 1.0)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)


def keyboard(key, x, y):
    if key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH)
glutInitWindowSize(400, 400)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0].encode())
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
