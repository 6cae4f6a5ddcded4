"""NeHe lesson 22-style multitexturing with GL_ARB_multitexture, PyOpenGL style
(``from OpenGL.GL.ARB.multitexture import *``, checked with glInitMultitextureARB): a quad with a
generated base texture on unit 0 and a generated light map modulating it on unit 1
(glActiveTextureARB, glMultiTexCoord2fARB)."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GL.ARB.multitexture import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

textures = []


def make_images(size=64):
    i, j = np.indices((size, size))
    base = np.empty((size, size, 3), dtype=np.uint8)
    bricks = ((i % 16) < 2) | (((j + 16 * ((i // 16) % 2)) % 32) < 2)
    base[...] = np.where(bricks[..., None], (200, 200, 200), (170, 60, 40))
    radius = np.hypot(i - size / 2 + 0.5, j - size / 2 + 0.5) / (size / 2)
    light = np.clip(255 * (1.2 - radius), 40, 255).astype(np.uint8)
    lightmap = np.stack([light, light, light], axis=-1)
    return base, lightmap


def InitGL(Width, Height):
    global textures
    if not glInitMultitextureARB():
        print("GL_ARB_multitexture is not available")
        sys.exit(1)
    units = glGetIntegerv(GL_MAX_TEXTURE_UNITS_ARB)
    print("texture units: %d" % units)
    textures = glGenTextures(2)
    for unit, name, image in zip((GL_TEXTURE0_ARB, GL_TEXTURE1_ARB), textures, make_images()):
        glActiveTextureARB(unit)
        glBindTexture(GL_TEXTURE_2D, name)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
        glEnable(GL_TEXTURE_2D)
    glActiveTextureARB(GL_TEXTURE0_ARB)
    glClearColor(0.0, 0.0, 0.0, 0.5)
    glClearDepth(1.0)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LEQUAL)
    glShadeModel(GL_SMOOTH)


def ReSizeGLScene(Width, Height):
    Height = max(Height, 1)
    glViewport(0, 0, Width, Height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def DrawGLScene():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -4.0)
    glRotatef(-30.0, 1.0, 0.0, 0.0)
    glBegin(GL_QUADS)
    corners = ((0.0, 0.0, -1.5, -1.0), (2.0, 0.0, 1.5, -1.0), (2.0, 2.0, 1.5, 1.0), (0.0, 2.0, -1.5, 1.0))
    for s, t, x, y in corners:
        glMultiTexCoord2fARB(GL_TEXTURE0_ARB, s, t)  # the base texture repeats twice
        glMultiTexCoord2fARB(GL_TEXTURE1_ARB, s / 2.0, t / 2.0)  # the light map once
        glVertex3f(x, y, 0.0)
    glEnd()
    glutSwapBuffers()


def keyPressed(key, x, y):
    if key == b'\x1b':
        sys.exit()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(640, 480)
glutInitWindowPosition(0, 0)
glutCreateWindow(b"NeHe's Multitexturing Tutorial")
glutDisplayFunc(DrawGLScene)
glutReshapeFunc(ReSizeGLScene)
glutKeyboardFunc(keyPressed)
InitGL(640, 480)
glutMainLoop()
