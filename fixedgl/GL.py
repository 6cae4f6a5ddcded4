"""``fixedgl.GL``: the drop-in for ``OpenGL.GL`` (``from fixedgl.GL import *`` works as with PyOpenGL).

Constants carry GL's numeric values; functions take PyOpenGL's argument conventions and run on
the current fixedgl context.
"""

from fixedgl.constants import *  # noqa: F403
from fixedgl.api.attrib import glPopAttrib, glPushAttrib
from fixedgl.api.current import *  # noqa: F403
from fixedgl.api.enable import glCullFace, glDisable, glEnable, glFrontFace, glIsEnabled
from fixedgl.api.lighting import (
    glColorMaterial, glGetLightfv, glGetLightiv, glGetMaterialfv, glGetMaterialiv, glLightf,
    glLightfv, glLighti, glLightiv, glLightModelf, glLightModelfv, glLightModeli, glLightModeliv,
    glMaterialf, glMaterialfv, glMateriali, glMaterialiv, glShadeModel,
)
from fixedgl.api.matrix import (
    glFrustum, glLoadIdentity, glLoadMatrixd, glLoadMatrixf, glLoadTransposeMatrixd,
    glLoadTransposeMatrixf, glMatrixMode, glMultMatrixd, glMultMatrixf, glMultTransposeMatrixd,
    glMultTransposeMatrixf, glOrtho, glPopMatrix, glPushMatrix, glRotated, glRotatef, glScaled,
    glScalef, glTranslated, glTranslatef,
)
from fixedgl.api.arrays import *  # noqa: F403
from fixedgl.api.framebuffer import *  # noqa: F403
from fixedgl.api.immediate import *  # noqa: F403
from fixedgl.api.lists import (
    glCallList, glCallLists, glDeleteLists, glEndList, glGenLists, glIsList, glListBase, glNewList,
)
from fixedgl.api.render_mode import (
    glFeedbackBuffer, glInitNames, glLoadName, glPassThrough, glPopName, glPushName, glRenderMode,
    glSelectBuffer,
)
from fixedgl.api.strings import glGetString
from fixedgl.api.textures import *  # noqa: F403
from fixedgl.api.viewport import glClipPlane, glDepthRange, glGetClipPlane, glPolygonMode, glViewport
from fixedgl.api.queries import glGetBooleanv, glGetDoublev, glGetError, glGetFloatv, glGetIntegerv
from fixedgl.errors import GLError
from fixedgl.extensions import *  # noqa: F403
