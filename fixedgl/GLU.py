"""``fixedgl.GLU``: the drop-in for ``OpenGL.GLU`` (``from fixedgl.GLU import *`` works as with PyOpenGL).

SGI's libGLU (as Mesa ships it) reimplemented on top of ``fixedgl.GL``:

* matrices: gluPerspective, gluLookAt, gluOrtho2D, gluPickMatrix, multiplied onto the current
  matrix with GL's matrix commands in float64; gluProject, gluUnProject, gluUnProject4 with
  PyOpenGL's signatures (optional matrices/viewport read from GL, tuples returned);
* quadrics: gluNewQuadric, gluDeleteQuadric, gluQuadricNormals, gluQuadricOrientation,
  gluQuadricDrawStyle, gluQuadricTexture, gluQuadricCallback (GLU_ERROR), gluSphere,
  gluCylinder, gluDisk, gluPartialDisk, making the same GL calls as libGLU with the same values;
* mipmaps: gluScaleImage, gluBuild{1D,2D,3D}Mipmaps, gluBuild{1D,2D,3D}MipmapLevels, with
  libGLU's scaling and box filters (``fixedgl/glu/mipmaps.py``);
* gluErrorString, gluGetString, gluCheckExtension;
* every GLU constant with PyOpenGL's values.

* the tessellator: gluNewTess, gluTessCallback, gluTessVertex & co. (fixedgl.glu.tessellator).

Not implemented: NURBS.
"""

from fixedgl.glu.constants import *  # noqa: F403
from fixedgl.glu.matrix import (
    gluLookAt, gluOrtho2D, gluPerspective, gluPickMatrix, gluProject, gluUnProject, gluUnProject4,
)
from fixedgl.glu.mipmaps import (
    gluBuild1DMipmapLevels, gluBuild1DMipmaps, gluBuild2DMipmapLevels, gluBuild2DMipmaps,
    gluBuild3DMipmapLevels, gluBuild3DMipmaps, gluScaleImage,
)
from fixedgl.glu.quadrics import (
    GLUQuadric, GLUquadric, gluCylinder, gluDeleteQuadric, gluDisk, gluNewQuadric, gluPartialDisk,
    gluQuadricCallback, gluQuadricDrawStyle, gluQuadricNormals, gluQuadricOrientation,
    gluQuadricTexture, gluSphere,
)
from fixedgl.glu.strings import gluCheckExtension, gluErrorString, gluGetString
from fixedgl.glu.tessellator import *  # noqa: F403
from fixedgl.pyopengl.glu_names import *  # noqa: F403  (PyOpenGL's error classes and types)
