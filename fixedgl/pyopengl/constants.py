"""``OpenGL.constants`` for fixedgl: the GL ctypes types and the core enums, as PyOpenGL's
backward-compatibility module gives them (``from OpenGL.constants import GLfloat, GL_TRUE``)."""

from fixedgl.constants import *  # noqa: F403
from fixedgl.pyopengl.types import *  # noqa: F403
