"""GL_COLOR_MATERIAL: per-vertex colors drive the ambient and diffuse material of a lit,
vertex-array mesh (a wavy surface colored by height)."""

import numpy as np
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *

N = 48


def surface():
    u, v = np.meshgrid(np.linspace(-2, 2, N), np.linspace(-2, 2, N))
    height = 0.35 * np.sin(2.0 * u) * np.cos(1.5 * v)
    du = 0.7 * np.cos(2.0 * u) * np.cos(1.5 * v)
    dv = -0.525 * np.sin(2.0 * u) * np.sin(1.5 * v)
    positions = np.stack([u, height, v], axis=-1)
    normals = np.stack([-du, np.ones_like(du), -dv], axis=-1)
    normals /= np.linalg.norm(normals, axis=-1, keepdims=True)
    t = (height - height.min()) / (height.max() - height.min())
    colors = np.stack([t, 0.3 + 0.4 * (1 - abs(2 * t - 1)), 1 - t], axis=-1)
    indices = []
    for i in range(N - 1):
        for j in range(N - 1):
            a, b, c, d = i * N + j, i * N + j + 1, (i + 1) * N + j + 1, (i + 1) * N + j
            indices += [a, d, c, b]
    return (positions.reshape(-1, 3).astype(np.float32), normals.reshape(-1, 3).astype(np.float32),
            colors.reshape(-1, 3).astype(np.float32), np.array(indices, dtype=np.uint32))


POSITIONS, NORMALS, COLORS, INDICES = surface()


def init():
    glClearColor(0.0, 0.0, 0.0, 1.0)
    glEnable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, (-1.0, 2.0, 1.5, 0.0))
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    glMaterialfv(GL_FRONT, GL_SPECULAR, (0.4, 0.4, 0.4, 1.0))
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0)


def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glLoadIdentity()
    gluLookAt(0.0, 3.0, 4.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_NORMAL_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(3, GL_FLOAT, 0, POSITIONS)
    glNormalPointer(GL_FLOAT, 0, NORMALS)
    glColorPointer(3, GL_FLOAT, 0, COLORS)
    glDrawElements(GL_QUADS, len(INDICES), GL_UNSIGNED_INT, INDICES)
    glDisableClientState(GL_COLOR_ARRAY)
    glDisableClientState(GL_NORMAL_ARRAY)
    glDisableClientState(GL_VERTEX_ARRAY)
    glutSwapBuffers()


def reshape(width, height):
    glViewport(0, 0, width, height)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(45.0, width / max(height, 1), 0.5, 20.0)
    glMatrixMode(GL_MODELVIEW)


def main():
    glutInit()
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
    glutInitWindowSize(480, 360)
    glutCreateWindow(b"color material")
    init()
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutMainLoop()


if __name__ == "__main__":
    main()
