"""PyOpenGL's generic names (glColor, glVertex, glNormal, glTranslate, glRotate, glScale,
glLight, glMaterial) and ctypes arrays (GLfloat_4, ``(GLfloat * 4)(...)``) for parameters:
a lit, depth-tested cube drawn face by face, double-buffered."""
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

FACES = [  # normal, four corners
    ((0, 0, 1), ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1))),
    ((0, 0, -1), ((-1, -1, -1), (-1, 1, -1), (1, 1, -1), (1, -1, -1))),
    ((1, 0, 0), ((1, -1, -1), (1, 1, -1), (1, 1, 1), (1, -1, 1))),
    ((-1, 0, 0), ((-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1))),
    ((0, 1, 0), ((-1, 1, -1), (-1, 1, 1), (1, 1, 1), (1, 1, -1))),
    ((0, -1, 0), ((-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1))),
]


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    glTranslate(0.0, 0.0, -6.0)
    glRotate(30.0, 1.0, 0.0, 0.0)
    glRotate(-40.0, 0.0, 1.0, 0.0)
    glScale(1.2, 1.0, 1.0)
    glBegin(GL_QUADS)
    for normal, corners in FACES:
        glNormal(*normal)
        for corner in corners:
            glVertex(corner)
    glEnd()
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, width / height, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)


glutInit()
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(300, 300)
glutCreateWindow(b"generic names")
glClearColor(0.05, 0.05, 0.1, 1.0)
glEnable(GL_DEPTH_TEST)
glEnable(GL_LIGHTING)
glEnable(GL_LIGHT0)
glLight(GL_LIGHT0, GL_POSITION, GLfloat_4(1.0, 2.0, 3.0, 0.0))
glLight(GL_LIGHT0, GL_DIFFUSE, (GLfloat * 4)(0.9, 0.9, 0.8, 1.0))
glMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, (0.2, 0.6, 0.9, 1.0))
glMaterial(GL_FRONT, GL_SPECULAR, GLfloat_4(0.5, 0.5, 0.5, 1.0))
glMaterial(GL_FRONT, GL_SHININESS, 30.0)
glColor(1.0, 1.0, 1.0)
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutMainLoop()
