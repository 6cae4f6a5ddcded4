"""Red Book (OpenGL 1.3 edition) multitex.c: one triangle with two texture units (glActiveTexture,
glMultiTexCoord2f): unit 0 GL_REPLACE with a rotated texture matrix, unit 1 GL_MODULATE."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

texNames = [0, 0]


def init():
    global texNames
    texels0 = np.zeros((32, 32, 4), dtype=np.uint8)
    texels1 = np.zeros((16, 16, 4), dtype=np.uint8)
    for i in range(32):
        for j in range(32):
            texels0[i, j] = (i, j, (i + j) // 2, 255)
    for i in range(16):
        for j in range(16):
            texels1[i, j] = (255, i, j, 255)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)
    glEnable(GL_DEPTH_TEST)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    texNames = glGenTextures(2)
    glBindTexture(GL_TEXTURE_2D, texNames[0])
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels0)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glBindTexture(GL_TEXTURE_2D, texNames[1])
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels1)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
    # Use the two texture objects to define two texture units for use in multitexturing
    glActiveTexture(GL_TEXTURE0)
    glEnable(GL_TEXTURE_2D)
    glBindTexture(GL_TEXTURE_2D, texNames[0])
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glMatrixMode(GL_TEXTURE)
    glLoadIdentity()
    glTranslatef(0.5, 0.5, 0.0)
    glRotatef(45.0, 0.0, 0.0, 1.0)
    glTranslatef(-0.5, -0.5, 0.0)
    glMatrixMode(GL_MODELVIEW)
    glActiveTexture(GL_TEXTURE1)
    glEnable(GL_TEXTURE_2D)
    glBindTexture(GL_TEXTURE_2D, texNames[1])
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glBegin(GL_TRIANGLES)
    glMultiTexCoord2f(GL_TEXTURE0, 0.0, 0.0)
    glMultiTexCoord2f(GL_TEXTURE1, 1.0, 0.0)
    glVertex2f(0.0, 0.0)
    glMultiTexCoord2f(GL_TEXTURE0, 0.5, 1.0)
    glMultiTexCoord2f(GL_TEXTURE1, 0.5, 0.0)
    glVertex2f(50.0, 100.0)
    glMultiTexCoord2f(GL_TEXTURE0, 1.0, 0.0)
    glMultiTexCoord2f(GL_TEXTURE1, 1.0, 1.0)
    glVertex2f(100.0, 0.0)
    glEnd()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        gluOrtho2D(0.0, 100.0, 0.0, 100.0 * h / w)
    else:
        gluOrtho2D(0.0, 100.0 * w / h, 0.0, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    if key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(250, 250)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0].encode())
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
