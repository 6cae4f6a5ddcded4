"""NeHe lesson 16 (cool looking fog), PyOpenGL/GLUT style: the lit, textured crate of lesson 07 in
GL_EXP fog of gray 0.5 (density 0.35, 'g' cycles GL_EXP / GL_EXP2 / GL_LINEAR); the crate
texture is generated and the crate starts tilted."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

xrot, yrot = 25.0, 35.0
z = -5.0
LightAmbient = [0.5, 0.5, 0.5, 1.0]
LightDiffuse = [1.0, 1.0, 1.0, 1.0]
LightPosition = [0.0, 0.0, 2.0, 1.0]
fogMode = [GL_EXP, GL_EXP2, GL_LINEAR]
fogfilter = 0
fogColor = [0.5, 0.5, 0.5, 1.0]
texture = 0


def crate_image(size=64):
    i, j = np.indices((size, size))
    border = (i < 6) | (i >= size - 6) | (j < 6) | (j >= size - 6) | (np.abs(i - j) < 4)
    grain = ((np.sin(i * 0.9) + 1.0) * 20).astype(np.uint8)
    image = np.empty((size, size, 3), dtype=np.uint8)
    image[..., 0] = np.where(border, 90, 170 + grain)
    image[..., 1] = np.where(border, 60, 120 + grain)
    image[..., 2] = np.where(border, 30, 60)
    return image


def LoadGLTextures():
    global texture
    image = crate_image()
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, 3, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, image)


def InitGL(Width, Height):
    LoadGLTextures()
    glEnable(GL_TEXTURE_2D)
    glShadeModel(GL_SMOOTH)
    glClearColor(0.5, 0.5, 0.5, 1.0)  # we'll clear to the color of the fog
    glClearDepth(1.0)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LEQUAL)
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST)
    glLightfv(GL_LIGHT1, GL_AMBIENT, LightAmbient)
    glLightfv(GL_LIGHT1, GL_DIFFUSE, LightDiffuse)
    glLightfv(GL_LIGHT1, GL_POSITION, LightPosition)
    glEnable(GL_LIGHT1)
    glEnable(GL_LIGHTING)
    glFogi(GL_FOG_MODE, fogMode[fogfilter])
    glFogfv(GL_FOG_COLOR, fogColor)
    glFogf(GL_FOG_DENSITY, 0.35)
    glHint(GL_FOG_HINT, GL_DONT_CARE)
    glFogf(GL_FOG_START, 1.0)
    glFogf(GL_FOG_END, 5.0)
    glEnable(GL_FOG)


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
    glTranslatef(0.0, 0.0, z)
    glRotatef(xrot, 1.0, 0.0, 0.0)
    glRotatef(yrot, 0.0, 1.0, 0.0)
    glBindTexture(GL_TEXTURE_2D, texture)
    glBegin(GL_QUADS)
    # Front Face
    glNormal3f(0.0, 0.0, 1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(-1.0, -1.0, 1.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(1.0, -1.0, 1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(1.0, 1.0, 1.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-1.0, 1.0, 1.0)
    # Back Face
    glNormal3f(0.0, 0.0, -1.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(-1.0, -1.0, -1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(-1.0, 1.0, -1.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(1.0, 1.0, -1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, -1.0)
    # Top Face
    glNormal3f(0.0, 1.0, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-1.0, 1.0, -1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(-1.0, 1.0, 1.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(1.0, 1.0, 1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(1.0, 1.0, -1.0)
    # Bottom Face
    glNormal3f(0.0, -1.0, 0.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(-1.0, -1.0, -1.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(1.0, -1.0, -1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 1.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(-1.0, -1.0, 1.0)
    # Right face
    glNormal3f(1.0, 0.0, 0.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(1.0, -1.0, -1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(1.0, 1.0, -1.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(1.0, 1.0, 1.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(1.0, -1.0, 1.0)
    # Left Face
    glNormal3f(-1.0, 0.0, 0.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(-1.0, -1.0, -1.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(-1.0, -1.0, 1.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(-1.0, 1.0, 1.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-1.0, 1.0, -1.0)
    glEnd()
    glutSwapBuffers()


def keyPressed(key, x, y):
    global fogfilter
    if key == b'\x1b':
        sys.exit()
    elif key in (b'g', b'G'):
        fogfilter = (fogfilter + 1) % 3
        glFogi(GL_FOG_MODE, fogMode[fogfilter])


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(640, 480)
glutInitWindowPosition(0, 0)
glutCreateWindow(b"NeHe's Cool Looking Fog Tutorial")
glutDisplayFunc(DrawGLScene)
glutIdleFunc(DrawGLScene)
glutReshapeFunc(ReSizeGLScene)
glutKeyboardFunc(keyPressed)
InitGL(640, 480)
glutMainLoop()
