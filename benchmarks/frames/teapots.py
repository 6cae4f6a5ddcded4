"""Three lit teapots (glutSolidTeapot), two lights, GL_NORMALIZE, rotating."""

import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

angle = 0.0


def init():
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_NORMALIZE)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    glLightfv(GL_LIGHT1, GL_POSITION, (-2.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (0.3, 0.3, 0.8, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0)


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, width / height, 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0, 2, 9, 0, 0, 0, 0, 1, 0)
    for k, (x, color) in enumerate(((-2.5, (0.8, 0.2, 0.2, 1.0)), (0.0, (0.2, 0.8, 0.2, 1.0)),
                                    (2.5, (0.2, 0.3, 0.9, 1.0)))):
        glPushMatrix()
        glTranslatef(x, 0.0, 0.0)
        glRotatef(angle + 40 * k, 0.0, 1.0, 0.0)
        glScalef(1.3, 1.3, 1.3)
        glMaterialfv(GL_FRONT, GL_DIFFUSE, color)
        glutSolidTeapot(0.8)
        glPopMatrix()
    glutSwapBuffers()


def idle():
    global angle
    angle += 3.0
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(640, 480)
glutCreateWindow(b"teapots")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutIdleFunc(idle)
glutMainLoop()
