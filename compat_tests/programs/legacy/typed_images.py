"""PyOpenGL's typed image call ``glTexImage2Dub`` (width and height taken from the array's
first two dimensions, the type from the suffix) with a non-square image, the generic
``glTexParameter`` (int and float forms) and ``glColor`` with a sequence: a textured,
color-modulated quad, double-buffered."""
import numpy as np
from OpenGL.GL import *
from OpenGL.GLUT import *


def init():
    glClearColor(0.0, 0.0, 0.0, 1.0)
    image = np.zeros((16, 8, 3), dtype=np.uint8)  # glTexImage2Dub: width 16, height 8
    image[:, :, 0] = np.linspace(0, 255, 16, dtype=np.uint8)[:, None]
    image[:, :, 1] = np.linspace(255, 0, 8, dtype=np.uint8)[None, :]
    image[::3, :, 2] = 255
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexParameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameter(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameter(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 0.5)
    glTexImage2Dub(GL_TEXTURE_2D, 0, GL_RGB, 0, GL_RGB, image)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    glEnable(GL_TEXTURE_2D)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor((1.0, 0.9, 0.7))
    glBegin(GL_QUADS)
    for s, t, x, y in ((0, 0, -0.9, -0.8), (1, 0, 0.9, -0.8), (1, 1, 0.9, 0.8), (0, 1, -0.9, 0.8)):
        glTexCoord2f(s, t)
        glVertex2f(x, y)
    glEnd()
    glutSwapBuffers()


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(256, 192)
glutCreateWindow(b"typed images")
init()
glutDisplayFunc(display)
glutMainLoop()
