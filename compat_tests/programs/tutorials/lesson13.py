"""NeHe lesson 13 (bitmap fonts), PyOpenGL/GLUT style: 96 display lists, one per character, each a
glutBitmapCharacter of GLUT_BITMAP_HELVETICA_18 (the lesson uses wglUseFontBitmaps); the text
is placed with glRasterPos2f and colored from the counters, printed with glListBase and
glCallLists."""
import math
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

base = 0
cnt1 = 0.0
cnt2 = 0.0


def BuildFont():
    global base
    base = glGenLists(96)  # storage for 96 characters
    for i in range(96):
        glNewList(base + i, GL_COMPILE)
        glutBitmapCharacter(GLUT_BITMAP_HELVETICA_18, 32 + i)
        glEndList()


def glPrint(text):
    if not text:
        return
    glPushAttrib(GL_LIST_BIT)  # pushes the display list bits
    glListBase(base - 32)  # sets the base character to 32
    glCallLists(text.encode())  # draws the display list text
    glPopAttrib()


def InitGL(Width, Height):
    glShadeModel(GL_SMOOTH)
    glClearColor(0.0, 0.0, 0.0, 0.5)
    glClearDepth(1.0)
    glEnable(GL_DEPTH_TEST)
    glDepthFunc(GL_LEQUAL)
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST)
    BuildFont()


def ReSizeGLScene(Width, Height):
    Height = max(Height, 1)
    glViewport(0, 0, Width, Height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 0.1, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def DrawGLScene():
    global cnt1, cnt2
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslatef(0.0, 0.0, -1.0)  # move one unit into the screen
    # pulsing colors based on text position
    glColor3f(1.0 * math.cos(cnt1), 1.0 * math.sin(cnt2), 1.0 - 0.5 * math.cos(cnt1 + cnt2))
    # position the text on the screen
    glRasterPos2f(-0.45 + 0.05 * math.cos(cnt1), 0.35 * math.sin(cnt2))
    glPrint("Active OpenGL Text With NeHe - %7.2f" % cnt1)
    glColor3f(1.0, 1.0, 0.0)
    glRasterPos2f(-0.3, -0.2)
    glPrint("GLUT bitmap font in display lists")
    cnt1 += 0.051
    cnt2 += 0.005
    glutSwapBuffers()


def keyPressed(key, x, y):
    if key == b'\x1b':
        glDeleteLists(base, 96)
        sys.exit()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(640, 480)
glutInitWindowPosition(0, 0)
glutCreateWindow(b"NeHe's Bitmap Font Tutorial")
glutDisplayFunc(DrawGLScene)
glutIdleFunc(DrawGLScene)
glutReshapeFunc(ReSizeGLScene)
glutKeyboardFunc(keyPressed)
InitGL(640, 480)
glutMainLoop()
