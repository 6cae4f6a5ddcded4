"""NeHe lesson 26 (clipping and reflections using the stencil buffer), PyOpenGL/GLUT style: the
floor is written into the stencil buffer, the ball's reflection drawn where the stencil is 1
(clip plane below the floor, the light mirrored too), the floor blended over it, then the ball.
The floor texture is generated, the ball is untextured (the lesson loads bitmaps) and the
scene is tilted towards the viewer so that the reflection lies inside the floor."""
import sys

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

LightAmb = [0.7, 0.7, 0.7, 1.0]
LightDif = [1.0, 1.0, 1.0, 1.0]
LightPos = [4.0, 4.0, 6.0, 1.0]
xrot, yrot = 20.0, 30.0
zoom = -7.0
height = 0.9
ballx = 2.35  # near the floor's edge: the stencil cuts the reflection off there
q = None
floor_texture = 0


def floor_image(size=64):
    i, j = np.indices((size, size))
    tile = ((i // 16) + (j // 16)) % 2 == 0
    image = np.empty((size, size, 3), dtype=np.uint8)
    image[...] = np.where(tile[..., None], (220, 200, 160), (120, 90, 60))
    return image


def InitGL(Width, Height):
    global q, floor_texture
    glShadeModel(GL_SMOOTH)
    glClearColor(0.2, 0.5, 1.0, 1.0)
    glClearDepth(1.0)
    glClearStencil(0)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LEQUAL)
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST)
    glEnable(GL_TEXTURE_2D)
    floor_texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, floor_texture)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR)
    image = floor_image()
    glTexImage2D(GL_TEXTURE_2D, 0, 3, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, image)
    glLightfv(GL_LIGHT0, GL_AMBIENT, LightAmb)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, LightDif)
    glLightfv(GL_LIGHT0, GL_POSITION, LightPos)
    glEnable(GL_LIGHT0)
    glEnable(GL_LIGHTING)
    q = gluNewQuadric()
    gluQuadricNormals(q, GL_SMOOTH)
    gluQuadricTexture(q, GL_FALSE)


def ReSizeGLScene(Width, Height):
    Height = max(Height, 1)
    glViewport(0, 0, Width, Height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def DrawObject():
    glDisable(GL_TEXTURE_2D)
    glColor3f(1.0, 1.0, 1.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, [0.9, 0.3, 0.2, 1.0])
    gluSphere(q, 0.35, 32, 16)
    glEnable(GL_TEXTURE_2D)


def DrawFloor():
    glBindTexture(GL_TEXTURE_2D, floor_texture)
    glBegin(GL_QUADS)
    glNormal3f(0.0, 1.0, 0.0)
    glTexCoord2f(0.0, 1.0); glVertex3f(-2.0, 0.0, 2.0)
    glTexCoord2f(0.0, 0.0); glVertex3f(-2.0, 0.0, -2.0)
    glTexCoord2f(1.0, 0.0); glVertex3f(2.0, 0.0, -2.0)
    glTexCoord2f(1.0, 1.0); glVertex3f(2.0, 0.0, 2.0)
    glEnd()


def DrawGLScene():
    eqr = [0.0, -1.0, 0.0, 0.0]  # plane equation to use for the reflected objects
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, -0.6, zoom)
    glRotatef(35.0, 1.0, 0.0, 0.0)  # look down on the floor, so the reflection shows in it
    glColorMask(0, 0, 0, 0)  # set color mask: the floor only goes into the stencil
    glEnable(GL_STENCIL_TEST)
    glStencilFunc(GL_ALWAYS, 1, 1)
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE)
    glDisable(GL_DEPTH_TEST)
    DrawFloor()
    glEnable(GL_DEPTH_TEST)
    glColorMask(1, 1, 1, 1)
    glStencilFunc(GL_EQUAL, 1, 1)  # we draw only where the stencil is 1
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP)
    glEnable(GL_CLIP_PLANE0)
    glClipPlane(GL_CLIP_PLANE0, eqr)
    glPushMatrix()
    glScalef(1.0, -1.0, 1.0)  # mirror y axis
    glLightfv(GL_LIGHT0, GL_POSITION, LightPos)  # set up light0
    glTranslatef(ballx, height, 0.0)
    glRotatef(xrot, 1.0, 0.0, 0.0)
    glRotatef(yrot, 0.0, 1.0, 0.0)
    DrawObject()  # the reflected sphere
    glPopMatrix()
    glDisable(GL_CLIP_PLANE0)
    glDisable(GL_STENCIL_TEST)
    glLightfv(GL_LIGHT0, GL_POSITION, LightPos)
    glEnable(GL_BLEND)
    glDisable(GL_LIGHTING)
    glColor4f(1.0, 1.0, 1.0, 0.8)  # 80 percent opaque floor
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    DrawFloor()
    glEnable(GL_LIGHTING)
    glDisable(GL_BLEND)
    glTranslatef(ballx, height, 0.0)
    glRotatef(xrot, 1.0, 0.0, 0.0)
    glRotatef(yrot, 0.0, 1.0, 0.0)
    DrawObject()  # the real sphere
    glFlush()
    glutSwapBuffers()


def keyPressed(key, x, y):
    if key == b'\x1b':
        sys.exit()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL)
glutInitWindowSize(640, 480)
glutInitWindowPosition(0, 0)
glutCreateWindow(b"Banu Octavian & NeHe's Stencil & Reflection Tutorial")
glutDisplayFunc(DrawGLScene)
glutIdleFunc(DrawGLScene)
glutReshapeFunc(ReSizeGLScene)
glutKeyboardFunc(keyPressed)
InitGL(640, 480)
glutMainLoop()
