"""glGetString: what this GL is. Legacy programs print these or test for extensions."""

from __future__ import annotations

from fixedgl import __version__
from fixedgl import constants as gl
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum

__all__ = ["glGetString"]

STRINGS: dict[int, bytes] = {
    gl.GL_VENDOR: b"fixedgl",
    gl.GL_RENDERER: b"fixedgl software fixed-function pipeline",
    gl.GL_VERSION: f"2.1 fixedgl {__version__}".encode(),
    gl.GL_SHADING_LANGUAGE_VERSION: b"",
    # The GL 1.x extensions whose behaviour fixedgl provides (all folded into GL 1.2-1.5).
    gl.GL_EXTENSIONS: b"GL_EXT_rescale_normal GL_EXT_separate_specular_color GL_ARB_transpose_matrix "
                      b"GL_EXT_draw_range_elements GL_EXT_vertex_array",
}


@entry_point(listable=False)
def glGetString(ctx: Context, name: int) -> bytes:
    """Bytes, as PyOpenGL returns them."""
    if name not in STRINGS:
        raise invalid_enum(f"{name!r} is not a glGetString name")
    return STRINGS[name]
