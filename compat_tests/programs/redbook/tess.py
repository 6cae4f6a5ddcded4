"""Red Book tess.c: GLU tessellation into display lists: a flat-shaded rectangle with a triangular
hole (glVertex3dv as the vertex callback), and a smooth-shaded self-intersecting star with
GLU_TESS_WINDING_POSITIVE and a combine callback that interpolates the new vertices' colors."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

startList = 0


def beginCallback(which):
    glBegin(which)


def errorCallback(errorCode):
    print("Tessellation Error: %s" % gluErrorString(errorCode), file=sys.stderr)
    sys.exit(0)


def endCallback():
    glEnd()


def vertexCallback(vertex):
    glColor3dv(vertex[3:6])
    glVertex3dv(vertex[0:3])


def combineCallback(coords, vertex_data, weight):
    """combineCallback is used to create a new vertex when edges intersect; its color is the
    weighted average of the (up to four) vertices it is made from."""
    vertex = [coords[0], coords[1], coords[2]]
    for i in range(3, 6):
        vertex.append(sum(w * data[i] for w, data in zip(weight, vertex_data) if data is not None))
    return vertex


def init():
    global startList
    rect = [[50.0, 50.0, 0.0], [200.0, 50.0, 0.0], [200.0, 200.0, 0.0], [50.0, 200.0, 0.0]]
    tri = [[75.0, 75.0, 0.0], [125.0, 175.0, 0.0], [175.0, 75.0, 0.0]]
    star = [[250.0, 50.0, 0.0, 1.0, 0.0, 1.0],
            [325.0, 200.0, 0.0, 1.0, 1.0, 0.0],
            [400.0, 50.0, 0.0, 0.0, 1.0, 1.0],
            [250.0, 150.0, 0.0, 1.0, 0.0, 0.0],
            [400.0, 150.0, 0.0, 0.0, 1.0, 0.0]]
    glClearColor(0.0, 0.0, 0.0, 0.0)
    startList = glGenLists(2)
    tobj = gluNewTess()
    gluTessCallback(tobj, GLU_TESS_VERTEX, glVertex3dv)
    gluTessCallback(tobj, GLU_TESS_BEGIN, beginCallback)
    gluTessCallback(tobj, GLU_TESS_END, endCallback)
    gluTessCallback(tobj, GLU_TESS_ERROR, errorCallback)
    # rectangle with triangular hole inside
    glNewList(startList, GL_COMPILE)
    glShadeModel(GL_FLAT)
    gluTessBeginPolygon(tobj, None)
    gluTessBeginContour(tobj)
    for point in rect:
        gluTessVertex(tobj, point, point)
    gluTessEndContour(tobj)
    gluTessBeginContour(tobj)
    for point in tri:
        gluTessVertex(tobj, point, point)
    gluTessEndContour(tobj)
    gluTessEndPolygon(tobj)
    glEndList()
    gluTessCallback(tobj, GLU_TESS_VERTEX, vertexCallback)
    gluTessCallback(tobj, GLU_TESS_BEGIN, beginCallback)
    gluTessCallback(tobj, GLU_TESS_END, endCallback)
    gluTessCallback(tobj, GLU_TESS_ERROR, errorCallback)
    gluTessCallback(tobj, GLU_TESS_COMBINE, combineCallback)
    # smooth shaded, self-intersecting star
    glNewList(startList + 1, GL_COMPILE)
    glShadeModel(GL_SMOOTH)
    gluTessProperty(tobj, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE)
    gluTessBeginPolygon(tobj, None)
    gluTessBeginContour(tobj)
    for point in star:
        gluTessVertex(tobj, point[0:3], point)
    gluTessEndContour(tobj)
    gluTessEndPolygon(tobj)
    glEndList()
    gluDeleteTess(tobj)


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glCallList(startList)
    glCallList(startList + 1)
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, w, 0.0, h)


def keyboard(key, x, y):
    if key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(500, 500)
glutCreateWindow(sys.argv[0].encode())
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
