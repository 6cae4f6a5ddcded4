"""A material gallery: a 4 x 3 grid of spheres, each with its own ambient, diffuse, specular,
shininess and emission (after the Red Book's material.c)."""

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

NO_MAT = (0.0, 0.0, 0.0, 1.0)
AMBIENT = (0.7, 0.7, 0.7, 1.0)
AMBIENT_COLOR = (0.8, 0.8, 0.2, 1.0)
DIFFUSE = (0.1, 0.5, 0.8, 1.0)
SPECULAR = (1.0, 1.0, 1.0, 1.0)
EMISSION = (0.3, 0.2, 0.2, 0.0)


def init():
    glClearColor(0.0, 0.1, 0.1, 0.0)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)
    glLightfv(GL_LIGHT0, GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 3.0, 2.0, 0.0))
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.4, 0.4, 0.4, 1.0))
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)


def sphere(x, y, ambient, specular, shininess, emission):
    glPushMatrix()
    glTranslatef(x, y, 0.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, DIFFUSE)
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular)
    glMaterialf(GL_FRONT, GL_SHININESS, shininess)
    glMaterialfv(GL_FRONT, GL_EMISSION, emission)
    glutSolidSphere(1.0, 32, 24)
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    rows = ((NO_MAT, 3.0), (AMBIENT, 0.0), (AMBIENT_COLOR, -3.0))
    for ambient, y in rows:
        sphere(-3.75, y, ambient, NO_MAT, 0.0, NO_MAT)  # diffuse only
        sphere(-1.25, y, ambient, SPECULAR, 5.0, NO_MAT)  # low shininess
        sphere(1.25, y, ambient, SPECULAR, 100.0, NO_MAT)  # high shininess
        sphere(3.75, y, ambient, NO_MAT, 0.0, EMISSION)  # emission
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    aspect = width / max(height, 1)
    glOrtho(-6.0, 6.0, -6.0 / aspect, 6.0 / aspect, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def main():
    glutInit()
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(600, 450)
    glutCreateWindow(b"material gallery")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
