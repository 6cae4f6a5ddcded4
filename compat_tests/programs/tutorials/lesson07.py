"""NeHe lesson 07 (texture filters, lighting and keyboard control), PyOpenGL/GLUT style: a lit,
textured crate with three texture objects, GL_NEAREST, GL_LINEAR and mipmapped (gluBuild2DMipmaps,
GL_LINEAR_MIPMAP_NEAREST); 'f' cycles them and 'l' toggles the light. The mipmapped filter is
the one shown first (the lesson starts with GL_NEAREST), and the crate image is generated."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

xrot, yrot = 20.0, 35.0
z = -6.0
light = True
LightAmbient = (0.5, 0.5, 0.5, 1.0)
LightDiffuse = (1.0, 1.0, 1.0, 1.0)
LightPosition = (0.0, 0.0, 2.0, 1.0)
filter_ = 2
textures = []


def crate_image(size=128):
    i, j = np.indices((size, size))
    plank = ((i // 16) % 2 == 0)
    border = (i < 8) | (i >= size - 8) | (j < 8) | (j >= size - 8)
    image = np.empty((size, size, 3), dtype=np.uint8)
    image[..., 0] = np.where(border, 100, np.where(plank, 190, 160) + (j % 16) * 2)
    image[..., 1] = np.where(border, 70, np.where(plank, 140, 115) + (j % 16))
    image[..., 2] = np.where(border, 40, 70)
    return image


def LoadGLTextures():
    global textures
    image = crate_image()
    ix, iy = image.shape[1], image.shape[0]
    textures = glGenTextures(3)
    # Create Nearest Filtered Texture
    glBindTexture(GL_TEXTURE_2D, textures[0])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glTexImage2D(GL_TEXTURE_2D, 0, 3, ix, iy, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
    # Create Linear Filtered Texture
    glBindTexture(GL_TEXTURE_2D, textures[1])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexImage2D(GL_TEXTURE_2D, 0, 3, ix, iy, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
    # Create MipMapped Texture
    glBindTexture(GL_TEXTURE_2D, textures[2])
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST)
    gluBuild2DMipmaps(GL_TEXTURE_2D, 3, ix, iy, GL_RGB, GL_UNSIGNED_BYTE, image)


def InitGL(Width, Height):
    LoadGLTextures()
    glEnable(GL_TEXTURE_2D)
    glShadeModel(GL_SMOOTH)
    glClearColor(0.0, 0.0, 0.0, 0.5)
    glClearDepth(1.0)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LEQUAL)
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST)
    glLightfv(GL_LIGHT1, GL_AMBIENT, LightAmbient)
    glLightfv(GL_LIGHT1, GL_DIFFUSE, LightDiffuse)
    glLightfv(GL_LIGHT1, GL_POSITION, LightPosition)
    glEnable(GL_LIGHT1)
    if light:
        glEnable(GL_LIGHTING)


def ReSizeGLScene(Width, Height):
    Height = max(Height, 1)
    glViewport(0, 0, Width, Height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


FACES = (  # normal, then (texcoord, vertex) x 4
    ((0, 0, 1), ((0, 0), (-1, -1, 1)), ((1, 0), (1, -1, 1)), ((1, 1), (1, 1, 1)), ((0, 1), (-1, 1, 1))),
    ((0, 0, -1), ((1, 0), (-1, -1, -1)), ((1, 1), (-1, 1, -1)), ((0, 1), (1, 1, -1)), ((0, 0), (1, -1, -1))),
    ((0, 1, 0), ((0, 1), (-1, 1, -1)), ((0, 0), (-1, 1, 1)), ((1, 0), (1, 1, 1)), ((1, 1), (1, 1, -1))),
    ((0, -1, 0), ((1, 1), (-1, -1, -1)), ((0, 1), (1, -1, -1)), ((0, 0), (1, -1, 1)), ((1, 0), (-1, -1, 1))),
    ((1, 0, 0), ((1, 0), (1, -1, -1)), ((1, 1), (1, 1, -1)), ((0, 1), (1, 1, 1)), ((0, 0), (1, -1, 1))),
    ((-1, 0, 0), ((0, 0), (-1, -1, -1)), ((1, 0), (-1, -1, 1)), ((1, 1), (-1, 1, 1)), ((0, 1), (-1, 1, -1))),
)


def DrawGLScene():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, z)
    glRotatef(xrot, 1.0, 0.0, 0.0)
    glRotatef(yrot, 0.0, 1.0, 0.0)
    glBindTexture(GL_TEXTURE_2D, textures[filter_])
    glBegin(GL_QUADS)
    for normal, *corners in FACES:
        glNormal3f(*normal)
        for texcoord, vertex in corners:
            glTexCoord2f(*texcoord)
            glVertex3f(*vertex)
    glEnd()
    glutSwapBuffers()


def keyPressed(key, x, y):
    global light, filter_
    if key == b'\x1b':
        sys.exit()
    elif key in (b'l', b'L'):
        light = not light
        if light:
            glEnable(GL_LIGHTING)
        else:
            glDisable(GL_LIGHTING)
    elif key in (b'f', b'F'):
        filter_ = (filter_ + 1) % 3


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(640, 480)
glutInitWindowPosition(0, 0)
glutCreateWindow(b"NeHe's Texture Filter Tutorial")
glutDisplayFunc(DrawGLScene)
glutIdleFunc(DrawGLScene)
glutReshapeFunc(ReSizeGLScene)
glutKeyboardFunc(keyPressed)
InitGL(640, 480)
glutMainLoop()
