"""Red Book jitter.h: sample offsets (in pixels) for antialiasing with the accumulation buffer,
and accum.c's accFrustum / accPerspective (which accpersp.c and dof.c each carry a copy of)."""
import math

from OpenGL.GL import *

j2 = [(0.246490, 0.249999), (-0.246490, -0.249999)]
j4 = [(-0.208147, 0.353730), (0.203849, -0.353780), (-0.292626, -0.149945), (0.296924, 0.149994)]
j8 = [(-0.334818, 0.435331), (0.286438, -0.393495), (0.459462, 0.141540), (-0.414498, -0.192829),
      (-0.183790, 0.082102), (-0.079263, -0.317383), (0.102254, 0.299133), (0.164216, -0.054399)]


def accFrustum(left, right, bottom, top, near, far, pixdx, pixdy, eyedx, eyedy, focus):
    viewport = glGetIntegerv(GL_VIEWPORT)
    xwsize = right - left
    ywsize = top - bottom
    dx = -(pixdx * xwsize / viewport[2] + eyedx * near / focus)
    dy = -(pixdy * ywsize / viewport[3] + eyedy * near / focus)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glFrustum(left + dx, right + dx, bottom + dy, top + dy, near, far)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(-eyedx, -eyedy, 0.0)


def accPerspective(fovy, aspect, near, far, pixdx, pixdy, eyedx, eyedy, focus):
    fov2 = ((fovy * math.pi) / 180.0) / 2.0
    top = near / (math.cos(fov2) / math.sin(fov2))
    bottom = -top
    right = top * aspect
    left = -right
    accFrustum(left, right, bottom, top, near, far, pixdx, pixdy, eyedx, eyedy, focus)
