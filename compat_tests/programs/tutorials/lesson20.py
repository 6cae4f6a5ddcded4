"""NeHe lesson 20 (masking), PyOpenGL/GLUT style: a scrolling textured background, then a sprite
drawn in two passes: its black-on-white mask with glBlendFunc(GL_DST_COLOR, GL_ZERO), then its
image with glBlendFunc(GL_ONE, GL_ONE). The three textures are generated (the lesson loads
bitmaps); ``roll`` starts at 0."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

textures = []
masking = True
roll = 0.0


def make_images(size=64):
    i, j = np.indices((size, size))
    background = np.empty((size, size, 3), dtype=np.uint8)
    background[..., 0] = (j * 4).astype(np.uint8)
    background[..., 1] = (i * 4).astype(np.uint8)
    background[..., 2] = np.where(((i // 16) + (j // 16)) % 2 == 0, 200, 60)
    inside = (i - size / 2 + 0.5) ** 2 + (j - size / 2 + 0.5) ** 2 < (size * 0.4) ** 2
    mask = np.where(inside, 0, 255).astype(np.uint8)[..., None].repeat(3, axis=2)
    image = np.zeros((size, size, 3), dtype=np.uint8)
    image[inside] = (255, 220, 40)
    image[inside & (np.abs(i - j) < 5)] = (200, 40, 40)
    return background, mask, image


def LoadGLTextures():
    global textures
    textures = glGenTextures(3)
    for name, image in zip(textures, make_images()):
        glBindTexture(GL_TEXTURE_2D, name)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
        glTexImage2D(GL_TEXTURE_2D, 0, 3, image.shape[1], image.shape[0], 0, GL_RGB,
                     GL_UNSIGNED_BYTE, image)


def InitGL(Width, Height):
    LoadGLTextures()
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearDepth(1.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glEnable(GL_TEXTURE_2D)


def ReSizeGLScene(Width, Height):
    Height = max(Height, 1)
    glViewport(0, 0, Width, Height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def textured_quad(s0, t0, s1, t1, size, z=0.0):
    glBegin(GL_QUADS)
    glTexCoord2f(s0, t0); glVertex3f(-size, -size, z)
    glTexCoord2f(s1, t0); glVertex3f(size, -size, z)
    glTexCoord2f(s1, t1); glVertex3f(size, size, z)
    glTexCoord2f(s0, t1); glVertex3f(-size, size, z)
    glEnd()


def DrawGLScene():
    global roll
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -2.0)
    glBindTexture(GL_TEXTURE_2D, textures[0])  # the background
    textured_quad(0.0, -roll + 0.0, 3.0, -roll + 3.0, 1.1)
    glEnable(GL_BLEND)
    glDisable(GL_DEPTH_TEST)
    glTranslatef(0.0, 0.0, -1.0)
    glRotatef(roll * 360, 0.0, 0.0, 1.0)
    if masking:
        glBlendFunc(GL_DST_COLOR, GL_ZERO)  # blend screen color with zero (makes black)
        glBindTexture(GL_TEXTURE_2D, textures[1])  # the mask
        textured_quad(0.0, 0.0, 1.0, 1.0, 1.1)
    glBlendFunc(GL_ONE, GL_ONE)  # copy image color to the screen
    glBindTexture(GL_TEXTURE_2D, textures[2])  # the image
    textured_quad(0.0, 0.0, 1.0, 1.0, 1.1)
    glEnable(GL_DEPTH_TEST)
    glDisable(GL_BLEND)
    roll += 0.002
    if roll > 1.0:
        roll -= 1.0
    glutSwapBuffers()


def keyPressed(key, x, y):
    global masking
    if key == b'\x1b':
        sys.exit()
    elif key in (b'm', b'M'):
        masking = not masking


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(640, 480)
glutInitWindowPosition(0, 0)
glutCreateWindow(b"NeHe's Masking Tutorial")
glutDisplayFunc(DrawGLScene)
glutIdleFunc(DrawGLScene)
glutReshapeFunc(ReSizeGLScene)
glutKeyboardFunc(keyPressed)
InitGL(640, 480)
glutMainLoop()
