"""``fixedgl.GL``: the drop-in for ``OpenGL.GL`` (``from fixedgl.GL import *`` works as with PyOpenGL).

Constants carry GL's numeric values; functions take PyOpenGL's argument conventions and run on
the current fixedgl context. Each ``fixedgl.api`` module lists its entry points in ``__all__``;
this namespace is their union, one line per area.
"""

from fixedgl.constants import *
from fixedgl.api.arrays import *
from fixedgl.api.attrib import *
from fixedgl.api.buffers import *
from fixedgl.api.client_attrib import *
from fixedgl.api.current import *
from fixedgl.api.enable import *
from fixedgl.api.evaluators import *
from fixedgl.api.framebuffer import *
from fixedgl.api.accum import *
from fixedgl.api.fog import *
from fixedgl.api.hints import *
from fixedgl.api.rasterization import *
from fixedgl.api.stencil import *
from fixedgl.api.immediate import *
from fixedgl.api.lighting import *
from fixedgl.api.lists import *
from fixedgl.api.matrix import *
from fixedgl.api.occlusion import *
from fixedgl.api.pixels import *
from fixedgl.api.pyopengl_names import *
from fixedgl.api.queries import *
from fixedgl.api.raster_pos import *
from fixedgl.api.render_mode import *
from fixedgl.api.strings import *
from fixedgl.api.textures import *
from fixedgl.api.texture_images import *
from fixedgl.api.compressed_textures import *
from fixedgl.api.multitexture import *
from fixedgl.api.texgen import *
from fixedgl.api.viewport import *
from fixedgl.errors import GLError
from fixedgl.extensions import *
from fixedgl.pyopengl import modules as _pyopengl_modules

# A package, so that PyOpenGL's fixedgl.GL.ARB.*, .EXT.*, .VERSION.* modules import (_pyopengl_modules).
__path__: list[str] = []
__getattr__ = _pyopengl_modules.module_getattr(__name__)  # an absent name says what fixedgl.GL has
