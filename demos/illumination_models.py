"""The lecture's illumination models (fixedgl extensions, off in plain GL) side by side.

Row 1: GL's Blinn-Phong specular (n . h)^s at shininess 5, 20, 80.
Row 2: the lecture's Phong specular (R . E)^s at the same exponents.
Row 3: one local light in front of each sphere, attenuated by GL's 1/(k0 + k1 d + k2 d^2), then
the radius falloffs linear, quadratic, smooth and Gaussian (radius 3).

fixedgl only: run it with ``python -m fixedgl run demos/illumination_models.py``.
"""

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

from fixedgl.extensions import *

EXPONENTS = (5.0, 20.0, 80.0)
COLUMNS = (-5.0, -2.5, 0.0, 2.5, 5.0)
FALLOFFS = (FIXEDGL_ATTENUATION_GL, FIXEDGL_ATTENUATION_LINEAR, FIXEDGL_ATTENUATION_QUADRATIC,
            FIXEDGL_ATTENUATION_SMOOTH, FIXEDGL_ATTENUATION_GAUSSIAN)
RADIUS = 3.0


def init():
    glClearColor(0.08, 0.08, 0.1, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.05, 0.05, 0.05, 1.0))
    # LIGHT0: a directional light up and to the left, for the specular rows
    glLightfv(GL_LIGHT0, GL_DIFFUSE, (0.7, 0.7, 0.7, 1.0))
    glLightfv(GL_LIGHT0, GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    # LIGHT1: a local light for the attenuation row
    glLightfv(GL_LIGHT1, GL_DIFFUSE, (1.0, 0.95, 0.8, 1.0))
    glLightfv(GL_LIGHT1, GL_SPECULAR, (0.0, 0.0, 0.0, 1.0))
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.5)
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.25)
    glLightf(GL_LIGHT1, FIXEDGL_ATTENUATION_RADIUS, RADIUS)


def sphere(x, y):
    glPushMatrix()
    glTranslatef(x, y, 0.0)
    glutSolidSphere(1.0, 40, 30)
    glPopMatrix()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glEnable(GL_LIGHT0)
    glDisable(GL_LIGHT1)
    glLightfv(GL_LIGHT0, GL_POSITION, (-1.0, 1.0, 0.6, 0.0))
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.2, 0.35, 0.7, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.7, 0.7, 0.7, 1.0))
    for model, y in ((FIXEDGL_BLINN_PHONG, 2.5), (FIXEDGL_PHONG, 0.0)):
        glLightModeli(FIXEDGL_SPECULAR_MODEL, model)
        for x, exponent in zip(COLUMNS[1:4], EXPONENTS):
            glMaterialf(GL_FRONT, GL_SHININESS, exponent)
            sphere(x, y)
    glLightModeli(FIXEDGL_SPECULAR_MODEL, FIXEDGL_BLINN_PHONG)
    glDisable(GL_LIGHT0)
    glEnable(GL_LIGHT1)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.8, 0.5, 0.3, 1.0))
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.0, 0.0, 0.0, 1.0))
    for x, falloff in zip(COLUMNS, FALLOFFS):
        glLighti(GL_LIGHT1, FIXEDGL_ATTENUATION_MODEL, falloff)
        glLightfv(GL_LIGHT1, GL_POSITION, (x - 0.9, -2.5 + 0.9, 1.3, 1.0))  # in front, up left
        sphere(x, -2.5)
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    aspect = width / max(height, 1)
    glOrtho(-6.5, 6.5, -6.5 / aspect, 6.5 / aspect, -10.0, 10.0)
    glMatrixMode(GL_MODELVIEW)


def main():
    glutInit()
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(650, 400)
    glutCreateWindow(b"illumination models")
    init()
    glutReshapeFunc(reshape)
    glutDisplayFunc(display)
    glutMainLoop()


if __name__ == "__main__":
    main()
