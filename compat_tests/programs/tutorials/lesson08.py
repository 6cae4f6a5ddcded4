"""NeHe lesson 08 (blending), written with ``from OpenGL import GL, GLU, GLUT``: a lit, textured
cube drawn translucent (glColor4f alpha 0.5, GL_SRC_ALPHA / GL_ONE, depth test off). Blending
is on from the start (the lesson waits for 'B'); the glass texture is generated."""
import sys

import numpy as np
from OpenGL import GL, GLU, GLUT

xrot, yrot = 30.0, 30.0
xspeed, yspeed = 0.0, 0.0
z = -5.0
LightAmbient = (0.5, 0.5, 0.5, 1.0)
LightDiffuse = (1.0, 1.0, 1.0, 1.0)
LightPosition = (0.0, 0.0, 2.0, 1.0)
texture = None
blend = True

CUBE = (  # normal, then (texcoord, vertex) x 4
    ((0, 0, 1), ((0, 0), (-1, -1, 1)), ((1, 0), (1, -1, 1)), ((1, 1), (1, 1, 1)), ((0, 1), (-1, 1, 1))),
    ((0, 0, -1), ((1, 0), (-1, -1, -1)), ((1, 1), (-1, 1, -1)), ((0, 1), (1, 1, -1)), ((0, 0), (1, -1, -1))),
    ((0, 1, 0), ((0, 1), (-1, 1, -1)), ((0, 0), (-1, 1, 1)), ((1, 0), (1, 1, 1)), ((1, 1), (1, 1, -1))),
    ((0, -1, 0), ((1, 1), (-1, -1, -1)), ((0, 1), (1, -1, -1)), ((0, 0), (1, -1, 1)), ((1, 0), (-1, -1, 1))),
    ((1, 0, 0), ((1, 0), (1, -1, -1)), ((1, 1), (1, 1, -1)), ((0, 1), (1, 1, 1)), ((0, 0), (1, -1, 1))),
    ((-1, 0, 0), ((0, 0), (-1, -1, -1)), ((1, 0), (-1, -1, 1)), ((1, 1), (-1, 1, 1)), ((0, 1), (-1, 1, -1))),
)


def glass_image(size=64):
    i, j = np.indices((size, size))
    streak = (np.abs((i + j) % 32 - 16) * 8).astype(np.uint8)
    image = np.empty((size, size, 3), dtype=np.uint8)
    image[..., 0] = 96 + streak // 2
    image[..., 1] = 160 + streak // 4
    image[..., 2] = 200 + streak // 8
    return image


def LoadGLTextures():
    global texture
    image = glass_image()
    texture = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, texture)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, 3, image.shape[1], image.shape[0], 0, GL.GL_RGB,
                    GL.GL_UNSIGNED_BYTE, image)


def InitGL(Width, Height):
    LoadGLTextures()
    GL.glEnable(GL.GL_TEXTURE_2D)
    GL.glShadeModel(GL.GL_SMOOTH)
    GL.glClearColor(0.0, 0.0, 0.0, 0.5)
    GL.glClearDepth(1.0)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glDepthFunc(GL.GL_LEQUAL)
    GL.glHint(GL.GL_PERSPECTIVE_CORRECTION_HINT, GL.GL_NICEST)
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_AMBIENT, LightAmbient)
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_DIFFUSE, LightDiffuse)
    GL.glLightfv(GL.GL_LIGHT1, GL.GL_POSITION, LightPosition)
    GL.glEnable(GL.GL_LIGHT1)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glColor4f(1.0, 1.0, 1.0, 0.5)  # full brightness, 50% alpha
    GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE)  # blending function for translucency based on source alpha
    if blend:
        GL.glEnable(GL.GL_BLEND)
        GL.glDisable(GL.GL_DEPTH_TEST)


def ReSizeGLScene(Width, Height):
    Height = max(Height, 1)
    GL.glViewport(0, 0, Width, Height)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def DrawGLScene():
    global xrot, yrot
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glLoadIdentity()
    GL.glTranslatef(0.0, 0.0, z)
    GL.glRotatef(xrot, 1.0, 0.0, 0.0)
    GL.glRotatef(yrot, 0.0, 1.0, 0.0)
    GL.glBindTexture(GL.GL_TEXTURE_2D, texture)
    GL.glBegin(GL.GL_QUADS)
    for normal, *corners in CUBE:
        GL.glNormal3f(*normal)
        for texcoord, vertex in corners:
            GL.glTexCoord2f(*texcoord)
            GL.glVertex3f(*vertex)
    GL.glEnd()
    xrot += xspeed
    yrot += yspeed
    GLUT.glutSwapBuffers()


def keyPressed(key, x, y):
    global blend
    if key == b'\x1b':
        sys.exit()
    elif key in (b'b', b'B'):
        blend = not blend
        if blend:
            GL.glEnable(GL.GL_BLEND)
            GL.glDisable(GL.GL_DEPTH_TEST)
        else:
            GL.glDisable(GL.GL_BLEND)
            GL.glEnable(GL.GL_DEPTH_TEST)


def main():
    GLUT.glutInit(sys.argv)
    GLUT.glutInitDisplayMode(GLUT.GLUT_RGBA | GLUT.GLUT_DOUBLE | GLUT.GLUT_DEPTH)
    GLUT.glutInitWindowSize(640, 480)
    GLUT.glutInitWindowPosition(0, 0)
    GLUT.glutCreateWindow(b"NeHe's Blending Tutorial")
    GLUT.glutDisplayFunc(DrawGLScene)
    GLUT.glutIdleFunc(DrawGLScene)
    GLUT.glutReshapeFunc(ReSizeGLScene)
    GLUT.glutKeyboardFunc(keyPressed)
    InitGL(640, 480)
    GLUT.glutMainLoop()


if __name__ == "__main__":
    main()
