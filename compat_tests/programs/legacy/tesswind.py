"""Red Book tesswind.c: four polygons (nested rectangles both ways round, a spiral, overlapping
quads and a triangle) tessellated under the current winding rule; 'w' cycles through the five."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

RULES = [GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
         GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO]
current_winding = GLU_TESS_WINDING_ODD
tobj = None
first_list = None


def make_new_lists():
    rects = [(50.0, 50.0, 0.0), (300.0, 50.0, 0.0), (300.0, 300.0, 0.0), (50.0, 300.0, 0.0),
             (100.0, 100.0, 0.0), (250.0, 100.0, 0.0), (250.0, 250.0, 0.0), (100.0, 250.0, 0.0),
             (150.0, 150.0, 0.0), (200.0, 150.0, 0.0), (200.0, 200.0, 0.0), (150.0, 200.0, 0.0)]
    spiral = [(400.0, 250.0, 0.0), (400.0, 50.0, 0.0), (50.0, 50.0, 0.0), (50.0, 400.0, 0.0),
              (350.0, 400.0, 0.0), (350.0, 100.0, 0.0), (100.0, 100.0, 0.0), (100.0, 350.0, 0.0),
              (300.0, 350.0, 0.0), (300.0, 150.0, 0.0), (150.0, 150.0, 0.0), (150.0, 300.0, 0.0),
              (250.0, 300.0, 0.0), (250.0, 200.0, 0.0), (200.0, 200.0, 0.0), (200.0, 250.0, 0.0)]
    quad1 = [(50.0, 150.0, 0.0), (350.0, 150.0, 0.0), (350.0, 200.0, 0.0), (50.0, 200.0, 0.0)]
    quad2 = [(100.0, 100.0, 0.0), (300.0, 100.0, 0.0), (300.0, 350.0, 0.0), (100.0, 350.0, 0.0)]
    tri = [(200.0, 50.0, 0.0), (250.0, 300.0, 0.0), (150.0, 300.0, 0.0)]

    gluTessProperty(tobj, GLU_TESS_WINDING_RULE, current_winding)
    polygons = [
        [rects[0:4], rects[4:8], rects[8:12]],
        [rects[0:4], rects[7:3:-1], rects[11:7:-1]],
        [spiral],
        [quad1, quad2, tri],
    ]
    for offset, contours in enumerate(polygons):
        glNewList(first_list + offset, GL_COMPILE)
        gluTessBeginPolygon(tobj, None)
        for contour in contours:
            gluTessBeginContour(tobj)
            for v in contour:
                gluTessVertex(tobj, v, v)
            gluTessEndContour(tobj)
        gluTessEndPolygon(tobj)
        glEndList()


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glPushMatrix()
    glCallList(first_list)
    glTranslatef(0.0, 500.0, 0.0)
    glCallList(first_list + 1)
    glTranslatef(500.0, -500.0, 0.0)
    glCallList(first_list + 2)
    glTranslatef(0.0, 500.0, 0.0)
    glCallList(first_list + 3)
    glPopMatrix()
    glFlush()


def begin_callback(which):
    glBegin(which)


def error_callback(error_code):
    print("Tessellation Error:", gluErrorString(error_code), file=sys.stderr)
    sys.exit(0)


def end_callback():
    glEnd()


def combine_callback(coords, data, weight):
    return (coords[0], coords[1], coords[2])


def init():
    global tobj, first_list
    glClearColor(0.0, 0.0, 0.0, 0.0)
    glShadeModel(GL_FLAT)
    tobj = gluNewTess()
    gluTessCallback(tobj, GLU_TESS_VERTEX, glVertex3dv)
    gluTessCallback(tobj, GLU_TESS_BEGIN, begin_callback)
    gluTessCallback(tobj, GLU_TESS_END, end_callback)
    gluTessCallback(tobj, GLU_TESS_ERROR, error_callback)
    gluTessCallback(tobj, GLU_TESS_COMBINE, combine_callback)
    first_list = glGenLists(4)
    make_new_lists()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    if w <= h:
        gluOrtho2D(0.0, 1000.0, 0.0, 1000.0 * h / w)
    else:
        gluOrtho2D(0.0, 1000.0 * w / h, 0.0, 1000.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def keyboard(key, x, y):
    global current_winding
    if key in (b"w", b"W"):
        current_winding = RULES[(RULES.index(current_winding) + 1) % len(RULES)]
        make_new_lists()
        glutPostRedisplay()
    elif key == b"\x1b":
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(500, 500)
glutCreateWindow(b"tesswind")
init()
glutDisplayFunc(display)
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutMainLoop()
