"""``import OpenGL.GL as gl`` style: blended, overlapping translucent quads over a
checkerboard texture (GL_TEXTURE_2D, GL_MODULATE), single-buffered, ended by glFlush."""
import numpy as np
import OpenGL.GL as gl
import OpenGL.GLUT as glut


def make_texture():
    checks = (np.indices((8, 8)).sum(axis=0) % 2).astype(np.uint8) * 255
    image = np.dstack([checks, checks, checks, np.full_like(checks, 255)])
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)


def quad(x0, y0, x1, y1, textured=False):
    gl.glBegin(gl.GL_QUADS)
    for s, t, x, y in ((0, 0, x0, y0), (1, 0, x1, y0), (1, 1, x1, y1), (0, 1, x0, y1)):
        if textured:
            gl.glTexCoord2f(s, t)
        gl.glVertex2f(x, y)
    gl.glEnd()


def display():
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glColor4f(1.0, 1.0, 1.0, 1.0)
    quad(-0.9, -0.9, 0.9, 0.9, textured=True)
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glColor4f(1.0, 0.0, 0.0, 0.5)
    quad(-0.6, -0.6, 0.3, 0.3)
    gl.glColor4f(0.0, 0.0, 1.0, 0.5)
    quad(-0.3, -0.3, 0.6, 0.6)
    gl.glDisable(gl.GL_BLEND)
    gl.glFlush()


glut.glutInit()
glut.glutInitDisplayMode(glut.GLUT_SINGLE | glut.GLUT_RGBA)
glut.glutInitWindowSize(256, 256)
glut.glutCreateWindow(b"import as")
gl.glClearColor(0.0, 0.0, 0.0, 0.0)
make_texture()
glut.glutDisplayFunc(display)
glut.glutMainLoop()
