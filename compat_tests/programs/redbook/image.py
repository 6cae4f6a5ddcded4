"""Red Book image.c: a 64x64 checkerboard drawn with glDrawPixels; dragging the mouse copies it
with glCopyPixels at the pixel zoom set with 'z' / 'Z'."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

checkImageWidth = 64
checkImageHeight = 64
checkImage = np.zeros((checkImageHeight, checkImageWidth, 3), dtype=np.uint8)

zoomFactor = 1.0
height = 0


def makeCheckImage():
    for i in range(checkImageHeight):
        for j in range(checkImageWidth):
            c = (((i & 0x8) == 0) ^ ((j & 0x8) == 0)) * 255
            checkImage[i, j] = (c, c, c)


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)
    makeCheckImage()
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glRasterPos2i(0, 0)
    glDrawPixels(checkImageWidth, checkImageHeight, GL_RGB, GL_UNSIGNED_BYTE, checkImage)
    glFlush()


def reshape(w, h):
    global height
    glViewport(0, 0, w, h)
    height = h
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, w, 0.0, h)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def motion(x, y):
    screeny = height - y
    glRasterPos2i(x, screeny)
    glPixelZoom(zoomFactor, zoomFactor)
    glCopyPixels(0, 0, checkImageWidth, checkImageHeight, GL_COLOR)
    glPixelZoom(1.0, 1.0)
    glFlush()


def keyboard(key, x, y):
    global zoomFactor
    if key in (b'r', b'R'):
        zoomFactor = 1.0
        glutPostRedisplay()
        print("zoomFactor reset to 1.0")
    elif key == b'z':
        zoomFactor = min(zoomFactor + 0.5, 3.0)
        print("zoomFactor is now %4.1f" % zoomFactor)
    elif key == b'Z':
        zoomFactor = max(zoomFactor - 0.5, 0.5)
        print("zoomFactor is now %4.1f" % zoomFactor)
    elif key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(250, 250)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0].encode())
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMotionFunc(motion)
glutMainLoop()
