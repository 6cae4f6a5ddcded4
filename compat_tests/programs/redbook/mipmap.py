"""Red Book mipmap.c: a long receding quad textured with six hand-made mipmap levels of six colors
(GL_NEAREST_MIPMAP_NEAREST, GL_DECAL), so the level chosen shows as bands."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

texName = 0
LEVEL_COLORS = ((32, (255, 255, 0, 255)), (16, (255, 0, 255, 255)), (8, (255, 0, 0, 255)),
                (4, (0, 255, 0, 255)), (2, (0, 0, 255, 255)), (1, (255, 255, 255, 255)))
mipmapImages = []


def makeImages():
    for size, color in LEVEL_COLORS:
        image = np.empty((size, size, 4), dtype=np.uint8)
        image[:, :] = color
        mipmapImages.append(image)


def init():
    global texName
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_FLAT)
    glTranslatef(0.0, 0.0, -3.6)
    makeImages()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    texName = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texName)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST)
    for level, image in enumerate(mipmapImages):
        size = image.shape[0]
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, image)
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL)
    glEnable(GL_TEXTURE_2D)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glBindTexture(GL_TEXTURE_2D, texName)
    glBegin(GL_QUADS)
    glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, -1.0, 0.0)
    glTexCoord2f(0.0, 8.0); glVertex3f(-2.0, 1.0, 0.0)
    glTexCoord2f(8.0, 8.0); glVertex3f(2000.0, 1.0, -6000.0)
    glTexCoord2f(8.0, 0.0); glVertex3f(2000.0, -1.0, -6000.0)
    glEnd()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60.0, w / h, 1.0, 30000.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    if key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(50, 50)
glutInitWindowPosition(50, 50)
glutCreateWindow(sys.argv[0].encode())
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
glutMainLoop()
