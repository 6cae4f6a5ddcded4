"""PyOpenGL's module style: ``from OpenGL import GL, GLU, GLUT`` and every call qualified
(``GL.glBegin``), with ``OpenGL.ERROR_CHECKING`` switched off first as many programs do.
A lit, depth-tested GLU sphere in front of a flat-shaded quad, double-buffered."""
import OpenGL

OpenGL.ERROR_CHECKING = False
from OpenGL import GL, GLU, GLUT  # noqa: E402


def display():
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glDisable(GL.GL_LIGHTING)
    GL.glColor3f(0.2, 0.3, 0.6)
    GL.glBegin(GL.GL_QUADS)
    for x, y in ((-2.0, -2.0), (2.0, -2.0), (2.0, 2.0), (-2.0, 2.0)):
        GL.glVertex3f(x, y, -1.5)
    GL.glEnd()
    GL.glEnable(GL.GL_LIGHTING)
    quadric = GLU.gluNewQuadric()
    GLU.gluSphere(quadric, 1.0, 32, 24)
    GLU.gluDeleteQuadric(quadric)
    GLUT.glutSwapBuffers()


def reshape(width, height):
    GL.glViewport(0, 0, width, height)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GLU.gluPerspective(40.0, width / height, 1.0, 20.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GLU.gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


GLUT.glutInit()
GLUT.glutInitDisplayMode(GLUT.GLUT_DOUBLE | GLUT.GLUT_RGB | GLUT.GLUT_DEPTH)
GLUT.glutInitWindowSize(320, 240)
GLUT.glutCreateWindow(b"pyopengl modules")
GL.glClearColor(0.1, 0.1, 0.1, 1.0)
GL.glEnable(GL.GL_DEPTH_TEST)
GL.glEnable(GL.GL_LIGHT0)
GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (2.0, 3.0, 4.0, 0.0))
GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.9, 0.5, 0.2, 1.0))
GL.glMaterialfv(GL.GL_FRONT, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
GL.glMaterialf(GL.GL_FRONT, GL.GL_SHININESS, 40.0)
GLUT.glutDisplayFunc(display)
GLUT.glutReshapeFunc(reshape)
GLUT.glutMainLoop()
