"""``fixedgl.GL``: the drop-in for ``OpenGL.GL`` (``from fixedgl.GL import *`` works as with PyOpenGL).

Constants carry GL's numeric values; functions take PyOpenGL's argument conventions and run on
the current fixedgl context. Each ``fixedgl.api`` module lists its entry points in ``__all__``;
this namespace is their union, one line per area.
"""

from fixedgl.constants import *
from fixedgl.api.arrays import *
from fixedgl.api.attrib import *
from fixedgl.api.current import *
from fixedgl.api.enable import *
from fixedgl.api.framebuffer import *
from fixedgl.api.immediate import *
from fixedgl.api.lighting import *
from fixedgl.api.lists import *
from fixedgl.api.matrix import *
from fixedgl.api.queries import *
from fixedgl.api.render_mode import *
from fixedgl.api.strings import *
from fixedgl.api.textures import *
from fixedgl.api.viewport import *
from fixedgl.errors import GLError
from fixedgl.extensions import *
