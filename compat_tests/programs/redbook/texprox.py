"""Red Book texprox.c: texture proxies: a 64x64 GL_RGBA8 and a 2048x2048 GL_RGBA16 proxy image,
with the GL_TEXTURE_COMPONENTS each gets printed.

The C display function exits at once; the port's display clears and flushes instead, so that
the run ends with a (blank) frame.
"""
import sys

from OpenGL.GL import *
from OpenGL.GLUT import *


def init():
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, None)
    proxyComponents = glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_COMPONENTS)
    print("proxyComponents are %d" % proxyComponents)
    if proxyComponents == GL_RGBA8:
        print("proxy allocation succeeded")
    else:
        print("proxy allocation failed")
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA16, 2048, 2048, 0, GL_RGBA, GL_UNSIGNED_SHORT, None)
    proxyComponents = glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_COMPONENTS)
    print("proxyComponents are %d" % proxyComponents)
    if proxyComponents == GL_RGBA16:
        print("proxy allocation succeeded")
    else:
        print("proxy allocation failed")


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(500, 500)
glutInitWindowPosition(100, 100)
glutCreateWindow(sys.argv[0].encode())
init()
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutMainLoop()
