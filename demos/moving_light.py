"""A light moved by the modelview (after the Red Book's movelight.c): the light's position is
given inside a rotated frame, so it orbits the torus while the camera stays put. Press a key or
let the idle callback turn it."""

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

spin = 30


def init():
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_SMOOTH)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_DEPTH_TEST)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glPushMatrix()
    glRotated(spin, 1.0, 0.0, 0.0)
    glRotated(spin * 0.7, 0.0, 1.0, 0.0)
    glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 0.0, 1.5, 1.0))  # moved by the rotation above
    glTranslated(0.0, 0.0, 1.5)
    glDisable(GL_LIGHTING)
    glColor3f(0.0, 1.0, 1.0)
    glutWireCube(0.1)  # where the light is
    glEnable(GL_LIGHTING)
    glPopMatrix()
    glutSolidTorus(0.275, 0.85, 24, 48)
    glPopMatrix()
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, width / max(height, 1), 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def idle():
    global spin
    spin = (spin + 2) % 360
    glutPostRedisplay()


def keyboard(key, x, y):
    if key in (b"\x1b", b"q"):
        glutLeaveMainLoop()
    else:
        idle()


def main():
    glutInit()
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(400, 400)
    glutCreateWindow(b"a light moved by the modelview")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutIdleFunc(idle)
    glutMainLoop()


if __name__ == "__main__":
    main()
