"""NeHe lesson 45-style vertex buffer objects, PyOpenGL style (``OpenGL.arrays.vbo``): a height-map
mesh (a generated sine landscape, the lesson loads a bitmap) in one interleaved color + position
VBO, drawn with glColorPointer / glVertexPointer offsets into the bound buffer and glDrawArrays."""
import sys

import numpy as np
from OpenGL.arrays import vbo
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

MESH_RESOLUTION = 4.0
MESH_HEIGHTSCALE = 1.0
GRID = 32
mesh_vbo = None
vertex_count = 0


def build_mesh():
    """Two triangles per grid cell, each vertex as (r, g, b, x, y, z) float32."""
    xs = np.linspace(-8.0, 8.0, GRID + 1)
    zs = np.linspace(-8.0, 8.0, GRID + 1)
    x, z = np.meshgrid(xs, zs, indexing="ij")
    y = MESH_HEIGHTSCALE * (np.sin(x * 0.7) * np.cos(z * 0.5) + 0.3 * np.sin(z * 1.3))
    shade = (y - y.min()) / (y.max() - y.min())
    cells = []
    for a, b in ((0, 0), (1, 0), (1, 1), (0, 0), (1, 1), (0, 1)):
        sx, sz = slice(a, GRID + a), slice(b, GRID + b)
        cells.append(np.stack([0.2 + 0.3 * shade[sx, sz], 0.4 + 0.6 * shade[sx, sz],
                               0.2 * (1 - shade[sx, sz]), x[sx, sz], y[sx, sz], z[sx, sz]], axis=-1))
    return np.stack(cells, axis=2).reshape(-1, 6).astype(np.float32)


def InitGL(Width, Height):
    global mesh_vbo, vertex_count
    data = build_mesh()
    vertex_count = len(data)
    mesh_vbo = vbo.VBO(data)
    glClearColor(0.0, 0.0, 0.0, 0.5)
    glClearDepth(1.0)
    glDepthFunc(GL_LEQUAL)
    glEnable(GL_DEPTH_TEST)
    glShadeModel(GL_SMOOTH)


def ReSizeGLScene(Width, Height):
    Height = max(Height, 1)
    glViewport(0, 0, Width, Height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, float(Width) / float(Height), 1.0, 100.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()


def DrawGLScene():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 9.0, 16.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glRotatef(25.0, 0.0, 1.0, 0.0)
    mesh_vbo.bind()
    try:
        glEnableClientState(GL_VERTEX_ARRAY)
        glEnableClientState(GL_COLOR_ARRAY)
        glColorPointer(3, GL_FLOAT, 24, mesh_vbo)
        glVertexPointer(3, GL_FLOAT, 24, mesh_vbo + 12)
        glDrawArrays(GL_TRIANGLES, 0, vertex_count)
    finally:
        mesh_vbo.unbind()
        glDisableClientState(GL_VERTEX_ARRAY)
        glDisableClientState(GL_COLOR_ARRAY)
    glutSwapBuffers()


def keyPressed(key, x, y):
    if key == b'\x1b':
        sys.exit()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(640, 480)
glutInitWindowPosition(0, 0)
glutCreateWindow(b"NeHe's Vertex Buffer Object Tutorial")
glutDisplayFunc(DrawGLScene)
glutReshapeFunc(ReSizeGLScene)
glutKeyboardFunc(keyPressed)
InitGL(640, 480)
glutMainLoop()
