"""Red Book (OpenGL 1.3 edition) cubemap.c: a lit sphere textured from a cube map of six 4x4
checkerboards, its coordinates generated with GL_NORMAL_MAP for s, t and r."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

imageSize = 4
images = [np.zeros((imageSize, imageSize, 4), dtype=np.uint8) for _ in range(6)]
ztrans = 0.0


def makeImages():
    for i in range(imageSize):
        for j in range(imageSize):
            c = (((i & 0x1) == 0) ^ ((j & 0x1) == 0)) * 255
            images[0][i, j] = (c, c, c, 255)
            images[1][i, j] = (c, c, 0, 255)
            images[2][i, j] = (c, 0, c, 255)
            images[3][i, j] = (0, c, c, 255)
            images[4][i, j] = (255, c, c, 255)
            images[5][i, j] = (c, c, 255, 255)


def init():
    diffuse = [1.0, 1.0, 1.0, 1.0]
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    makeImages()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    faces = ((GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0), (GL_TEXTURE_CUBE_MAP_NEGATIVE_X, 3),
             (GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 1), (GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 4),
             (GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 2), (GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 5))
    for face, index in faces:
        glTexImage2D(face, 0, GL_RGBA, imageSize, imageSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, images[index])
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP)
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP)
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP)
    glEnable(GL_TEXTURE_GEN_S)
    glEnable(GL_TEXTURE_GEN_T)
    glEnable(GL_TEXTURE_GEN_R)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_TEXTURE_CUBE_MAP)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_AUTO_NORMAL)
    glEnable(GL_NORMALIZE)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(0.0, 0.0, ztrans)
    glutSolidSphere(5.0, 20, 10)
    glPopMatrix()
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, w / h, 1.0, 300.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -20.0)


def keyboard(key, x, y):
    global ztrans
    if key == b'f':
        ztrans = ztrans - 0.2
        glutPostRedisplay()
    elif key == b'b':
        ztrans = ztrans + 0.2
        glutPostRedisplay()
    elif key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(400, 400)
glutInitWindowPosition(50, 50)
glutCreateWindow(sys.argv[0].encode())
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
