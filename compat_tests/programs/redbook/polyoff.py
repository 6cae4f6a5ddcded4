"""Red Book polyoff.c: a lit sphere drawn filled with GL_POLYGON_OFFSET_FILL, then again as a white
wireframe (glPolygonMode GL_LINE) on top of it, both from one display list."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

list_ = 0
spinx = 0
spiny = 0
tdist = 0.0
polyfactor = 1.0
polyunits = 1.0


def display():
    mat_diffuse = [1.0, 0.0, 0.5, 1.0]
    black = [0.0, 0.0, 0.0, 1.0]
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glPushMatrix()
    glTranslatef(0.0, 0.0, tdist)
    glRotatef(spinx, 1.0, 0.0, 0.0)
    glRotatef(spiny, 0.0, 1.0, 0.0)
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat_diffuse)
    glMaterialfv(GL_FRONT, GL_SPECULAR, black)
    glMaterialf(GL_FRONT, GL_SHININESS, 0.0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_POLYGON_OFFSET_FILL)
    glPolygonOffset(polyfactor, polyunits)
    glCallList(list_)
    glDisable(GL_POLYGON_OFFSET_FILL)
    glDisable(GL_LIGHTING)
    glDisable(GL_LIGHT0)
    glColor3f(1.0, 1.0, 1.0)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glCallList(list_)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL)
    glPopMatrix()
    glFlush()


def gfxinit():
    global list_
    light_ambient = [0.0, 0.0, 0.0, 1.0]
    light_diffuse = [1.0, 1.0, 1.0, 1.0]
    light_specular = [1.0, 1.0, 1.0, 1.0]
    light_position = [1.0, 1.0, 1.0, 0.0]
    global_ambient = [0.2, 0.2, 0.2, 1.0]
    glClearColor(0.0, 0.0, 0.0, 1.0)
    list_ = glGenLists(1)
    glNewList(list_, GL_COMPILE)
    glutSolidSphere(1.0, 20, 12)
    glEndList()
    glEnable(GL_DEPTH_TEST)
    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient)
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse)
    glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular)
    glLightfv(GL_LIGHT0, GL_POSITION, light_position)
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient)


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, width / height, 1.0, 10.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def keyboard(key, x, y):
    global tdist, polyfactor, polyunits
    if key == b't':
        tdist = min(tdist + 0.5, 4.0)
    elif key == b'T':
        tdist = max(tdist - 0.5, -4.0)
    elif key == b'F':
        polyfactor += 0.1
        print("polyfactor is %f" % polyfactor)
    elif key == b'f':
        polyfactor -= 0.1
        print("polyfactor is %f" % polyfactor)
    elif key == b'U':
        polyunits += 1.0
        print("polyunits is %f" % polyunits)
    elif key == b'u':
        polyunits -= 1.0
        print("polyunits is %f" % polyunits)
    elif key == b'\x1b':
        sys.exit(0)
    glutPostRedisplay()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(450, 450)
glutCreateWindow(sys.argv[0].encode())
glutReshapeFunc(reshape)
glutDisplayFunc(display)
glutKeyboardFunc(keyboard)
gfxinit()
glutMainLoop()
