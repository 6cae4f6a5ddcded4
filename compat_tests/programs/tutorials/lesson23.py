"""NeHe lesson 23 (sphere environment mapping), written with ``import OpenGL.GL as gl``: a lit
GLU sphere whose texture coordinates come from glTexGen GL_SPHERE_MAP, in front of a plain
textured background quad. The environment image is generated (the lesson loads a bitmap)."""
import sys

import numpy as np
import OpenGL.GL as gl
import OpenGL.GLU as glu
import OpenGL.GLUT as glut

xrot, yrot = 20.0, 30.0
LightAmbient = [0.2, 0.2, 0.2, 1.0]
LightDiffuse = [1.0, 1.0, 1.0, 1.0]
LightPosition = [0.0, 0.0, 2.0, 1.0]
quadratic = None
textures = []


def environment_image(size=128):
    i, j = np.indices((size, size)) / (size - 1)
    image = np.empty((size, size, 3), dtype=np.uint8)
    image[..., 0] = (255 * i).astype(np.uint8)
    image[..., 1] = (255 * (1 - np.abs(2 * j - 1))).astype(np.uint8)
    image[..., 2] = np.where(((i * 8).astype(int) + (j * 8).astype(int)) % 2 == 0, 255, 40)
    return image


def LoadGLTextures():
    global textures
    image = environment_image()
    textures = gl.glGenTextures(2)
    for name in textures:
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, image.shape[1], image.shape[0], 0, gl.GL_RGB,
                        gl.GL_UNSIGNED_BYTE, image)
        image = image[:, ::-1].copy()  # the background is the mirror image


def InitGL(Width, Height):
    global quadratic
    LoadGLTextures()
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glClearColor(0.0, 0.0, 0.0, 0.5)
    gl.glClearDepth(1.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LEQUAL)
    gl.glHint(gl.GL_PERSPECTIVE_CORRECTION_HINT, gl.GL_NICEST)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_AMBIENT, LightAmbient)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, LightDiffuse)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, LightPosition)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glEnable(gl.GL_LIGHTING)
    quadratic = glu.gluNewQuadric()
    glu.gluQuadricNormals(quadratic, glu.GLU_SMOOTH)
    glu.gluQuadricTexture(quadratic, gl.GL_TRUE)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
    gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)


def ReSizeGLScene(Width, Height):
    Height = max(Height, 1)
    gl.glViewport(0, 0, Width, Height)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def DrawGLScene():
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -10.0)
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glEnable(gl.GL_TEXTURE_GEN_T)
    gl.glBindTexture(gl.GL_TEXTURE_2D, textures[0])
    gl.glPushMatrix()
    gl.glRotatef(xrot, 1.0, 0.0, 0.0)
    gl.glRotatef(yrot, 0.0, 1.0, 0.0)
    glu.gluSphere(quadratic, 1.3, 32, 32)
    gl.glPopMatrix()
    gl.glDisable(gl.GL_TEXTURE_GEN_S)
    gl.glDisable(gl.GL_TEXTURE_GEN_T)
    gl.glBindTexture(gl.GL_TEXTURE_2D, textures[1])  # the background
    gl.glTranslatef(0.0, 0.0, -24.0)
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glTexCoord2f(0.0, 0.0); gl.glVertex3f(-13.3, -10.0, 10.0)
    gl.glTexCoord2f(1.0, 0.0); gl.glVertex3f(13.3, -10.0, 10.0)
    gl.glTexCoord2f(1.0, 1.0); gl.glVertex3f(13.3, 10.0, 10.0)
    gl.glTexCoord2f(0.0, 1.0); gl.glVertex3f(-13.3, 10.0, 10.0)
    gl.glEnd()
    glut.glutSwapBuffers()


def keyPressed(key, x, y):
    if key == b'\x1b':
        sys.exit()


glut.glutInit(sys.argv)
glut.glutInitDisplayMode(glut.GLUT_RGBA | glut.GLUT_DOUBLE | glut.GLUT_DEPTH)
glut.glutInitWindowSize(640, 480)
glut.glutInitWindowPosition(0, 0)
glut.glutCreateWindow(b"NeHe's Sphere Mapping Tutorial")
glut.glutDisplayFunc(DrawGLScene)
glut.glutIdleFunc(DrawGLScene)
glut.glutReshapeFunc(ReSizeGLScene)
glut.glutKeyboardFunc(keyPressed)
InitGL(640, 480)
glut.glutMainLoop()
