"""Red Book stroke.c: a stroked font of five letters, one display list of line strips per letter,
two sentences printed with glListBase / glCallLists(len, GL_BYTE, text)."""
import sys

from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

PT = 1
STROKE = 2
END = 3

Adata = [(0, 0, PT), (0, 9, PT), (1, 10, PT), (4, 10, PT), (5, 9, PT), (5, 0, STROKE),
         (0, 5, PT), (5, 5, END)]
Edata = [(5, 0, PT), (0, 0, PT), (0, 10, PT), (5, 10, STROKE), (0, 5, PT), (4, 5, END)]
Pdata = [(0, 0, PT), (0, 10, PT), (4, 10, PT), (5, 9, PT), (5, 6, PT), (4, 5, PT), (0, 5, END)]
Rdata = [(0, 0, PT), (0, 10, PT), (4, 10, PT), (5, 9, PT), (5, 6, PT), (4, 5, PT), (0, 5, STROKE),
         (3, 5, PT), (5, 0, END)]
Sdata = [(0, 1, PT), (1, 0, PT), (4, 0, PT), (5, 1, PT), (5, 4, PT), (4, 5, PT), (1, 5, PT),
         (0, 6, PT), (0, 9, PT), (1, 10, PT), (4, 10, PT), (5, 9, END)]

test1 = "A SPARE SERAPE APPEARS AS"
test2 = "APES PREPARE RARE PEPPERS"


def drawLetter(letter):
    """Interprets the instructions from the array for that letter and renders the letter
    with line segments."""
    glBegin(GL_LINE_STRIP)
    for x, y, kind in letter:
        glVertex2fv([float(x), float(y)])
        if kind == STROKE:
            glEnd()
            glBegin(GL_LINE_STRIP)
        elif kind == END:
            glEnd()
            glTranslatef(8.0, 0.0, 0.0)
            return


def init():
    """Create a display list for each of 6 characters."""
    glShadeModel(GL_FLAT)
    base = glGenLists(128)
    glListBase(base)
    for character, data in (('A', Adata), ('E', Edata), ('P', Pdata), ('R', Rdata), ('S', Sdata)):
        glNewList(base + ord(character), GL_COMPILE)
        drawLetter(data)
        glEndList()
    glNewList(base + ord(' '), GL_COMPILE)
    glTranslatef(8.0, 0.0, 0.0)
    glEndList()


def printStrokedString(s):
    glCallLists(len(s), GL_BYTE, s.encode())


def display():
    glClear(GL_COLOR_BUFFER_BIT)
    glColor3f(1.0, 1.0, 1.0)
    glPushMatrix()
    glScalef(2.0, 2.0, 2.0)
    glTranslatef(10.0, 30.0, 0.0)
    printStrokedString(test1)
    glPopMatrix()
    glPushMatrix()
    glScalef(2.0, 2.0, 2.0)
    glTranslatef(10.0, 13.0, 0.0)
    printStrokedString(test2)
    glPopMatrix()
    glFlush()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0.0, w, 0.0, h)


def keyboard(key, x, y):
    if key == b' ':
        glutPostRedisplay()
    elif key == b'\x1b':
        sys.exit(0)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB)
glutInitWindowSize(440, 120)
glutCreateWindow(sys.argv[0].encode())
init()
glutReshapeFunc(reshape)
glutKeyboardFunc(keyboard)
glutDisplayFunc(display)
glutMainLoop()
