"""Red Book (OpenGL 1.2 edition) texture3d.c: a 16x16x16 RGB 3D texture (glTexImage3D) sampled
on two quads whose r coordinate runs across them."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

iWidth = 16
iHeight = 16
iDepth = 16
image = np.zeros((iDepth, iHeight, iWidth, 3), dtype=np.uint8)
texName = 0


def makeImage():
    for s in range(16):
        for t in range(16):
            for r in range(16):
                image[r, t, s] = (s * 17, t * 17, r * 17)


def init():
    global texName
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)
    glEnable(GL_DEPTH_TEST)
    makeImage()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    texName = glGenTextures(1)
    glBindTexture(GL_TEXTURE_3D, texName)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_CLAMP)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, iWidth, iHeight, iDepth, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
    glEnable(GL_TEXTURE_3D)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glBegin(GL_QUADS)
    glTexCoord3f(0.0, 0.0, 0.0); glVertex3f(-2.25, -1.0, 0.0)
    glTexCoord3f(0.0, 1.0, 0.0); glVertex3f(-2.25, 1.0, 0.0)
    glTexCoord3f(1.0, 1.0, 1.0); glVertex3f(-0.25, 1.0, 0.0)
    glTexCoord3f(1.0, 0.0, 1.0); glVertex3f(-0.25, -1.0, 0.0)
    glTexCoord3f(0.0, 0.0, 1.0); glVertex3f(0.25, -1.0, 0.0)
    glTexCoord3f(0.0, 1.0, 1.0); glVertex3f(0.25, 1.0, 0.0)
    glTexCoord3f(1.0, 1.0, 0.0); glVertex3f(2.25, 1.0, 0.0)
    glTexCoord3f(1.0, 0.0, 0.0); glVertex3f(2.25, -1.0, 0.0)
    glEnd()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, w / h, 1.0, 30.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -4.0)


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
