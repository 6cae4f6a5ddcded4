"""``OpenGL.arrays`` for fixedgl: PyOpenGL's array classes (:mod:`.arraydatatype`) and ``vbo``."""

from fixedgl.pyopengl.arrays.arraydatatype import *  # noqa: F403
from fixedgl.pyopengl.arrays.arraydatatype import __all__ as _datatypes

__all__ = list(_datatypes)
