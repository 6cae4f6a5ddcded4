"""Three colored spot lights with attenuation on a finely tessellated floor, and a teapot."""

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

SPOTS = (  # position, direction, color
    ((-2.0, 3.0, 1.0, 1.0), (0.5, -1.0, -0.3), (1.0, 0.2, 0.2, 1.0)),
    ((2.0, 3.0, 1.0, 1.0), (-0.5, -1.0, -0.3), (0.2, 1.0, 0.2, 1.0)),
    ((0.0, 3.0, -2.0, 1.0), (0.0, -1.0, 0.6), (0.3, 0.3, 1.0, 1.0)),
)


def init():
    glClearColor(0.05, 0.05, 0.05, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0.05, 0.05, 0.05, 1.0))
    for i, (_, _, color) in enumerate(SPOTS):
        light = GL_LIGHT0 + i
        glEnable(light)
        glLightfv(light, GL_DIFFUSE, color)
        glLightfv(light, GL_SPECULAR, color)
        glLightf(light, GL_SPOT_CUTOFF, 35.0)
        glLightf(light, GL_SPOT_EXPONENT, 12.0)
        glLightf(light, GL_CONSTANT_ATTENUATION, 0.3)
        glLightf(light, GL_LINEAR_ATTENUATION, 0.05)
        glLightf(light, GL_QUADRATIC_ATTENUATION, 0.01)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.8, 0.8, 0.8, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0)


def floor(size=4.0, steps=40):
    step = 2 * size / steps
    glNormal3f(0.0, 1.0, 0.0)
    for i in range(steps):
        glBegin(GL_QUAD_STRIP)
        for j in range(steps + 1):
            glVertex3f(-size + j * step, 0.0, -size + (i + 1) * step)
            glVertex3f(-size + j * step, 0.0, -size + i * step)
        glEnd()


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 3.5, 7.0, 0.0, 0.5, 0.0, 0.0, 1.0, 0.0)
    for i, (position, direction, _) in enumerate(SPOTS):
        glLightfv(GL_LIGHT0 + i, GL_POSITION, position)
        glLightfv(GL_LIGHT0 + i, GL_SPOT_DIRECTION, direction)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.8, 0.8, 0.8, 1.0))
    floor()
    glPushMatrix()
    glTranslatef(0.0, 0.75, 0.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.9, 0.9, 0.7, 1.0))
    glFrontFace(GL_CW)  # GLUT's teapot is wound clockwise
    glutSolidTeapot(1.0)
    glFrontFace(GL_CCW)
    glPopMatrix()
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, width / max(height, 1), 0.5, 30.0)
    glMatrixMode(GL_MODELVIEW)


def main():
    glutInit()
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(480, 360)
    glutCreateWindow(b"spot lights with attenuation")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMainLoop()


if __name__ == "__main__":
    main()
