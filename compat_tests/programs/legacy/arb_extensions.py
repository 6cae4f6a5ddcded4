"""Extension-module style: ``OpenGL.GL.ARB.multitexture`` / ``EXT.rescale_normal`` /
``SGIS.texture_edge_clamp`` names, checked with glInit*/bool() before use as programs of the
GL 1.2 era do, with a core fallback. A textured quad on unit 0 (GL_CLAMP_TO_EDGE_SGIS) and a lit
sphere scaled down with GL_RESCALE_NORMAL_EXT, double-buffered."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GL.ARB.multitexture import *
from OpenGL.GL.EXT.rescale_normal import GL_RESCALE_NORMAL_EXT, glInitRescaleNormalEXT
from OpenGL.GL.SGIS.texture_edge_clamp import GL_CLAMP_TO_EDGE_SGIS
from OpenGL.GLU import *
from OpenGL.GLUT import *


def init():
    # Extension checks need a current context (PyOpenGL answers False before one exists).
    if not glInitMultitextureARB():
        sys.exit("GL_ARB_multitexture is required")
    active_texture = glActiveTextureARB if glActiveTextureARB else glActiveTexture
    glClearColor(0.0, 0.0, 0.0, 1.0)
    stripes = np.zeros((4, 16, 3), dtype=np.uint8)
    stripes[:, ::2] = (255, 200, 40)
    stripes[:, 1::2] = (40, 90, 200)
    active_texture(GL_TEXTURE0_ARB)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE_SGIS)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE_SGIS)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, stripes)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    if glInitRescaleNormalEXT():
        glEnable(GL_RESCALE_NORMAL_EXT)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_TEXTURE_2D)
    glBegin(GL_QUADS)
    for s, t, x, y in ((-0.25, 0.0, -1.8, -1.0), (1.25, 0.0, 1.8, -1.0), (1.25, 1.0, 1.8, 1.0),
                       (-0.25, 1.0, -1.8, 1.0)):
        glMultiTexCoord2fARB(GL_TEXTURE0_ARB, s, t)
        glVertex3f(x, y, -1.0)
    glEnd()
    glDisable(GL_TEXTURE_2D)
    glEnable(GL_LIGHTING)
    glPushMatrix()
    glScalef(0.5, 0.5, 0.5)
    quadric = gluNewQuadric()
    gluSphere(quadric, 1.0, 24, 16)
    gluDeleteQuadric(quadric)
    glPopMatrix()
    glDisable(GL_LIGHTING)
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-2.0, 2.0, -1.5, 1.5, -5.0, 5.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(320, 240)
glutCreateWindow(b"arb extensions")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
