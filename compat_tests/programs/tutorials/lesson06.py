"""NeHe lesson 06 (texture mapping), PyOpenGL/GLUT style: a spinning cube with one texture on all
six faces; the texture is a generated 64x64 checkerboard (the lesson loads NeHe.bmp) and the cube
starts at a fixed tilt so the first frame shows three faces."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

ESCAPE = b'\x1b'
window = 0
xrot = 30.0
yrot = 40.0
zrot = 0.0
texture = 0


def LoadTextures():
    global texture
    i, j = np.indices((64, 64))
    checker = (((i // 8) + (j // 8)) % 2).astype(np.uint8)
    image = np.zeros((64, 64, 3), dtype=np.uint8)
    image[..., 0] = 255 * checker
    image[..., 1] = 64 + 128 * (1 - checker)
    image[..., 2] = (4 * j).astype(np.uint8)
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, 3, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, image.tobytes())
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)


def InitGL(Width, Height):
    LoadTextures()
    glEnable(GL_TEXTURE_2D)
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glClearDepth(1.0)
    glDepthFunc(GL_LESS)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


def ReSizeGLScene(Width, Height):
    if Height == 0:
        Height = 1
    glViewport(0, 0, Width, Height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)


FACES = (
    # front, back, top, bottom, right, left: (texcoord, vertex) pairs
    (((0, 0), (-1, -1, 1)), ((1, 0), (1, -1, 1)), ((1, 1), (1, 1, 1)), ((0, 1), (-1, 1, 1))),
    (((1, 0), (-1, -1, -1)), ((1, 1), (-1, 1, -1)), ((0, 1), (1, 1, -1)), ((0, 0), (1, -1, -1))),
    (((0, 1), (-1, 1, -1)), ((0, 0), (-1, 1, 1)), ((1, 0), (1, 1, 1)), ((1, 1), (1, 1, -1))),
    (((1, 1), (-1, -1, -1)), ((0, 1), (1, -1, -1)), ((0, 0), (1, -1, 1)), ((1, 0), (-1, -1, 1))),
    (((1, 0), (1, -1, -1)), ((1, 1), (1, 1, -1)), ((0, 1), (1, 1, 1)), ((0, 0), (1, -1, 1))),
    (((0, 0), (-1, -1, -1)), ((1, 0), (-1, -1, 1)), ((1, 1), (-1, 1, 1)), ((0, 1), (-1, 1, -1))),
)


def DrawGLScene():
    global xrot, yrot, zrot
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -5.0)
    glRotatef(xrot, 1.0, 0.0, 0.0)
    glRotatef(yrot, 0.0, 1.0, 0.0)
    glRotatef(zrot, 0.0, 0.0, 1.0)
    glBindTexture(GL_TEXTURE_2D, texture)
    glBegin(GL_QUADS)
    for face in FACES:
        for (s, t), (x, y, z) in face:
            glTexCoord2f(s, t)
            glVertex3f(x, y, z)
    glEnd()
    xrot = xrot + 0.2
    yrot = yrot + 0.2
    zrot = zrot + 0.2
    glutSwapBuffers()


def keyPressed(key, x, y):
    if key == ESCAPE:
        glutDestroyWindow(window)
        sys.exit()


def main():
    global window
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(640, 480)
    glutInitWindowPosition(0, 0)
    window = glutCreateWindow(b"Jeff Molofee's GL Code Tutorial ... NeHe '99")
    glutDisplayFunc(DrawGLScene)
    glutIdleFunc(DrawGLScene)
    glutReshapeFunc(ReSizeGLScene)
    glutKeyboardFunc(keyPressed)
    InitGL(640, 480)
    glutMainLoop()


print("Hit ESC key to quit.")
main()
