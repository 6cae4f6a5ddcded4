"""glGetString: what this GL is. Legacy programs print these or test for extensions."""

from __future__ import annotations

from fixedgl import __version__
from fixedgl import constants as gl
from fixedgl.context import Context
from fixedgl.entry import entry_point
from fixedgl.errors import invalid_enum

__all__ = ["glGetString"]

# The extensions whose entry points, state and errors fixedgl provides (most were folded into
# GL 1.2-1.5 core; PyOpenGL's ``glInit*`` checks read this list for those without functions).
# Where one is not drawn yet (texture env combine and dot3, cube maps and 3D textures beyond
# their state), the README's coverage table says so.
EXTENSIONS = (
    "GL_ARB_multitexture", "GL_ARB_transpose_matrix", "GL_ARB_vertex_buffer_object",
    "GL_ARB_window_pos", "GL_ARB_point_parameters", "GL_ARB_occlusion_query",
    "GL_ARB_texture_compression", "GL_ARB_texture_env_add", "GL_ARB_texture_env_combine",
    "GL_ARB_texture_env_dot3", "GL_ARB_texture_border_clamp", "GL_ARB_texture_mirrored_repeat",
    "GL_ARB_texture_cube_map",
    "GL_EXT_bgra", "GL_EXT_blend_color", "GL_EXT_blend_minmax", "GL_EXT_blend_subtract",
    "GL_EXT_blend_func_separate", "GL_EXT_blend_equation_separate", "GL_EXT_copy_texture",
    "GL_EXT_draw_range_elements", "GL_EXT_fog_coord", "GL_EXT_multi_draw_arrays", "GL_EXT_packed_pixels",
    "GL_EXT_polygon_offset", "GL_EXT_rescale_normal", "GL_EXT_secondary_color",
    "GL_EXT_separate_specular_color", "GL_EXT_stencil_wrap", "GL_EXT_subtexture",
    "GL_EXT_texture_edge_clamp", "GL_EXT_texture_env_add", "GL_EXT_texture_env_combine",
    "GL_EXT_texture_lod_bias", "GL_SGIS_generate_mipmap", "GL_SGIS_texture_edge_clamp",
    "GL_SGIS_texture_lod",
)

STRINGS: dict[int, bytes] = {
    gl.GL_VENDOR: b"fixedgl",
    gl.GL_RENDERER: b"fixedgl software fixed-function pipeline",
    # The version whose every entry point and state fixedgl has (GL 2.0's shaders it has not).
    gl.GL_VERSION: f"1.5 fixedgl {__version__}".encode(),
    gl.GL_SHADING_LANGUAGE_VERSION: b"",
    gl.GL_EXTENSIONS: " ".join(EXTENSIONS).encode(),
}


@entry_point(listable=False)
def glGetString(ctx: Context, name: int) -> bytes:
    """Bytes, as PyOpenGL returns them."""
    if name not in STRINGS:
        raise invalid_enum(f"{name!r} is not a glGetString name")
    return STRINGS[name]
