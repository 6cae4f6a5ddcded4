"""PyOpenGL's module surface in fixedgl: its own names in ``fixedgl.GL`` (types, generic and typed
functions, version checks), the extension and version modules, ``OpenGL.arrays`` and the VBO
wrapper, and the argument forms PyOpenGL programs pass.

Expected values come from PyOpenGL's definitions (``OpenGL/GL/exceptional.py``, ``images.py``,
``OpenGL/GL/__init__.py``: which typed call a generic name makes), from the Khronos enum registry,
and from the installed PyOpenGL itself (read in a separate process).
"""

from __future__ import annotations

import array
import ctypes
import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import fixedgl
import fixedgl.GL as gl
from fixedgl import constants
from fixedgl.pyopengl import extension_table
from fixedgl.pyopengl.arrays import ArrayDatatype, GLfloatArray, GLubyteArray, GLuintArray
from fixedgl.pyopengl.arrays.vbo import VBO
from fixedgl.pyopengl.error import Error, GLError, NullFunction, NullFunctionError

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def calls(monkeypatch):
    """Replace core functions by recorders: ``calls.record("glColor3d")`` then read ``calls.log``."""

    class Recorder:
        log: list[tuple[str, tuple]] = []

        def record(self, *names: str) -> None:
            for name in names:
                def recorder(*args, _name=name):
                    self.log.append((_name, args))
                monkeypatch.setattr(gl, name, recorder, raising=False)

    recorder = Recorder()
    recorder.log = []
    return recorder


# --- names PyOpenGL's OpenGL.GL has -----------------------------------------------------------

def _pyopengl_gl_names(module: str = "OpenGL.GL") -> set[str]:
    """Every public name of the installed PyOpenGL's ``module`` (on OSMesa, in its own process)."""
    code = (f"import json, {module} as G\n"
            "print(json.dumps(sorted(n for n in dir(G) if not n.startswith('_'))))")
    env = {**os.environ, "PYOPENGL_PLATFORM": "osmesa"}
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
    return set(json.loads(done.stdout))


@pytest.mark.parametrize("library, extras", [("GLU", "glu_names"), ("GLUT", "glut_names")])
def test_glu_and_glut_carry_pyopengls_extra_names(library, extras):
    """PyOpenGL's GLU has its error classes and GLU's ctypes types, its GLUT the GL types and enums."""
    module = importlib.import_module(f"fixedgl.pyopengl.{extras}")
    library_module = importlib.import_module(f"fixedgl.{library}")
    assert set(module.__all__) - _pyopengl_gl_names(f"OpenGL.{library}") == set()
    assert all(getattr(library_module, name) is getattr(module, name) for name in module.__all__)


def test_pyopengl_names_are_pyopengls_own():
    """fixedgl invents no PyOpenGL name: each of its own is in PyOpenGL's OpenGL.GL, and the common
    ones programs use are all there."""
    from fixedgl.api import pyopengl_names

    real = _pyopengl_gl_names()
    assert set(pyopengl_names.__all__) - real == set()
    wanted = {"glColor", "glVertex", "glNormal", "glTexCoord", "glTranslate", "glRotate", "glScale",
              "glLight", "glMaterial", "glRasterPos", "glTexParameter", "glGetFloat", "glGetInteger",
              "glGetDouble", "glGetBoolean", "glReadPixelsub", "glReadPixelsf", "glTexImage2Dub",
              "glTexImage2Df",
              "glDrawPixelsub", "glDrawElementsui", "GLfloat", "GLfloat_3", "GLfloat_4", "GLdouble_3",
              "GLint", "GLuint", "GLenum", "GLubyte", "glInitGl15VERSION", "GLError", "GLerror"}
    assert wanted <= real
    assert {name for name in wanted if not hasattr(gl, name)} == set()


def test_ctypes_types_are_pyopengls():
    assert gl.GLfloat is ctypes.c_float and gl.GLdouble is ctypes.c_double
    assert gl.GLint is ctypes.c_int and gl.GLuint is ctypes.c_uint and gl.GLenum is ctypes.c_uint
    assert gl.GLubyte is ctypes.c_ubyte and gl.GLboolean is ctypes.c_ubyte
    assert gl.GLfloat_4._type_ is ctypes.c_float and gl.GLfloat_4._length_ == 4
    assert gl.GLdouble_3._length_ == 3


# --- generic names: the typed call each makes (PyOpenGL's dispatch) ----------------------------

@pytest.mark.parametrize("args, call", [
    ((1, 0.5, 0), ("glColor3d", (1, 0.5, 0))),
    ((1, 0.5, 0, 0.25), ("glColor4d", (1, 0.5, 0, 0.25))),
])
def test_glColor_with_numbers(calls, args, call):  # noqa: N802
    calls.record("glColor3d", "glColor4d")
    gl.glColor(*args)
    assert calls.log == [call]


@pytest.mark.parametrize("value, name", [((1, 0, 0), "glColor3fv"), ([0, 1, 0, 0.5], "glColor4fv"),
                                         (np.array([0.5, 0.5, 0.5], dtype="f"), "glColor3fv")])
def test_glColor_with_a_sequence(calls, value, name):  # noqa: N802
    calls.record("glColor3fv", "glColor4fv")
    gl.glColor(value)
    (called, (values,)), = calls.log
    assert called == name and values.dtype == np.float32 and list(values) == list(np.asarray(value, "f"))


def test_glColor_sets_the_current_color():  # noqa: N802
    gl.glColor(0.25, 0.5, 0.75)
    assert list(gl.glGetFloatv(gl.GL_CURRENT_COLOR)) == [0.25, 0.5, 0.75, 1.0]
    gl.glColor((1.0, 0.0, 0.5, 0.5))
    assert list(gl.glGetFloatv(gl.GL_CURRENT_COLOR)) == [1.0, 0.0, 0.5, 0.5]


def test_glColor_rejects_other_counts():  # noqa: N802
    with pytest.raises(ValueError, match="glColor"):
        gl.glColor(1, 2)
    with pytest.raises(ValueError, match="glColor"):
        gl.glColor((1, 2))


@pytest.mark.parametrize("generic", ["glVertex", "glRasterPos"])
@pytest.mark.parametrize("args, count", [((1, 2), 2), ((1, 2, 3), 3), ((1, 2, 3, 4), 4), (((1, 2, 3),), 3)])
def test_vertex_and_raster_pos_dispatch_by_count(calls, generic, args, count):
    calls.record(*(f"{generic}{n}d" for n in (2, 3, 4)))
    getattr(gl, generic)(*args)
    values = args[0] if len(args) == 1 else args
    assert calls.log == [(f"{generic}{count}d", tuple(values))]


def test_glVertex_rejects_other_counts():  # noqa: N802
    with pytest.raises(ValueError, match="glVertex"):
        gl.glVertex(1)


@pytest.mark.parametrize("alias, core", [
    ("glRotate", "glRotated"), ("glTranslate", "glTranslated"), ("glScale", "glScaled"),
    ("glNormal", "glNormal3d"), ("glTexCoord", "glTexCoord2d"), ("glLight", "glLightfv"),
    ("glGetFloat", "glGetFloatv"), ("glGetInteger", "glGetIntegerv"), ("glGetDouble", "glGetDoublev"),
    ("glGetBoolean", "glGetBooleanv"),
])
def test_short_aliases_call_their_core_function(calls, alias, core):
    calls.record(core)
    getattr(gl, alias)(1, 2, 3)
    assert calls.log == [(core, (1, 2, 3))]


def test_short_aliases_give_the_core_results():
    gl.glTranslate(1, 2, 3)
    gl.glScale(2, 2, 2)
    assert list(gl.glGetFloat(gl.GL_MODELVIEW_MATRIX)[3]) == [1, 2, 3, 1]
    assert gl.glGetFloat(gl.GL_MODELVIEW_MATRIX)[0][0] == 2
    gl.glNormal(0, 1, 0)
    assert list(gl.glGetFloat(gl.GL_CURRENT_NORMAL)) == [0, 1, 0]
    gl.glTexCoord(0.5, 0.25)
    assert list(gl.glGetFloat(gl.GL_CURRENT_TEXTURE_COORDS)) == [0.5, 0.25, 0, 1]
    gl.glLight(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.5, 0.5, 0.5, 1))
    assert list(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE)) == [0.5, 0.5, 0.5, 1]
    assert int(gl.glGetInteger(gl.GL_MATRIX_MODE)) == gl.GL_MODELVIEW


def test_glMaterial_dispatch(calls):  # noqa: N802
    calls.record("glMaterialf", "glMaterialfv")
    gl.glMaterial(gl.GL_FRONT, gl.GL_SHININESS, 20)
    gl.glMaterial(gl.GL_FRONT, gl.GL_DIFFUSE, (1, 0, 0, 1))
    assert calls.log[0] == ("glMaterialf", (gl.GL_FRONT, gl.GL_SHININESS, 20))
    name, (face, pname, values) = calls.log[1]
    assert (name, face, pname, list(values)) == ("glMaterialfv", gl.GL_FRONT, gl.GL_DIFFUSE, [1, 0, 0, 1])


def test_glTexParameter_dispatch(calls):  # noqa: N802
    calls.record("glTexParameterf", "glTexParameteri", "glTexParameterfv")
    gl.glTexParameter(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameter(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_PRIORITY, 0.5)
    gl.glTexParameter(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (1, 0, 0, 1))
    assert [name for name, _ in calls.log] == ["glTexParameteri", "glTexParameterf", "glTexParameterfv"]


def test_generic_name_of_an_absent_core_function_names_it(monkeypatch):
    monkeypatch.delattr(gl, "glColor4d")
    with pytest.raises(AttributeError, match="fixedgl does not provide glColor4d") as raised:
        gl.glColor(1, 0, 0, 1)
    assert raised.value.name == "glColor4d"


# --- typed image and index functions (PyOpenGL's images.py / pointers.py) -----------------------

def test_typed_tex_image_takes_size_and_type_from_the_array(calls):
    calls.record("glTexImage2D", "glTexSubImage2D", "glTexImage1D")
    pixels = np.zeros((4, 2, 3), dtype=np.float64)
    gl.glTexImage2Dub(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 0, gl.GL_RGB, pixels)
    gl.glTexSubImage2Df(gl.GL_TEXTURE_2D, 0, 1, 1, gl.GL_RGB, pixels)
    gl.glTexImage1Dus(gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 0, gl.GL_RGB, np.zeros((8, 3)))
    (_, image), (_, sub), (_, line) = calls.log
    assert image[:8] == (gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 2, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
    assert image[8].dtype == np.uint8
    assert sub[:8] == (gl.GL_TEXTURE_2D, 0, 1, 1, 4, 2, gl.GL_RGB, gl.GL_FLOAT) and sub[8].dtype == np.float32
    assert line[:7] == (gl.GL_TEXTURE_1D, 0, gl.GL_RGB, 8, 0, gl.GL_RGB, gl.GL_UNSIGNED_SHORT)


def test_typed_3d_images(calls):
    calls.record("glTexImage3D", "glTexSubImage3D")
    volume = np.zeros((4, 2, 3, 1))
    gl.glTexImage3Df(gl.GL_TEXTURE_3D, 0, gl.GL_LUMINANCE, 0, gl.GL_LUMINANCE, volume)
    gl.glTexSubImage3Dub(gl.GL_TEXTURE_3D, 0, 1, 0, 2, gl.GL_LUMINANCE, volume)
    (_, image), (_, sub) = calls.log
    assert image[:9] == (gl.GL_TEXTURE_3D, 0, gl.GL_LUMINANCE, 4, 2, 3, 0, gl.GL_LUMINANCE, gl.GL_FLOAT)
    assert sub[:10] == (gl.GL_TEXTURE_3D, 0, 1, 0, 2, 4, 2, 3, gl.GL_LUMINANCE, gl.GL_UNSIGNED_BYTE)


def test_typed_draw_pixels_and_elements(calls):
    calls.record("glDrawPixels", "glDrawElements")
    gl.glDrawPixelsub(gl.GL_RGBA, np.zeros((3, 5, 4)))
    gl.glDrawElementsui(gl.GL_TRIANGLES, [0, 1, 2, 2, 1, 3])
    (_, draw), (_, elements) = calls.log
    assert draw[:4] == (3, 5, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    assert elements[:3] == (gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_INT) and elements[3].dtype == np.uint32


def test_typed_image_needs_an_image_array():
    with pytest.raises(ValueError, match="glTexImage2Dub"):
        gl.glTexImage2Dub(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 0, gl.GL_RGB, [1, 2, 3])


def test_typed_read_pixels_reads_what_glReadPixels_reads():  # noqa: N802
    gl.glClearColor(1.0, 0.5, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    assert gl.glReadPixelsub(0, 0, 2, 1, gl.GL_RGBA) == gl.glReadPixels(0, 0, 2, 1, gl.GL_RGBA,
                                                                        gl.GL_UNSIGNED_BYTE)
    assert np.array_equal(gl.glReadPixelsf(0, 0, 2, 1, gl.GL_RGBA),
                          gl.glReadPixels(0, 0, 2, 1, gl.GL_RGBA, gl.GL_FLOAT))


# --- argument forms -------------------------------------------------------------------------

@pytest.mark.parametrize("value", [
    (gl.GLfloat * 4)(0.25, 0.5, 0.75, 1.0),
    gl.GLfloat_4(0.25, 0.5, 0.75, 1.0),
    ctypes.cast(gl.GLfloat_4(0.25, 0.5, 0.75, 1.0), ctypes.POINTER(gl.GLfloat)),
    array.array("f", [0.25, 0.5, 0.75, 1.0]),
    np.array([0.25, 0.5, 0.75, 1.0], dtype=np.float16),
    [[0.25, 0.5], [0.75, 1.0]],
], ids=["ctypes-array", "GLfloat_4", "ctypes-pointer", "array.array", "float16", "nested"])
def test_vector_arguments_in_every_form(value):
    gl.glColor4fv(value)
    assert list(gl.glGetFloatv(gl.GL_CURRENT_COLOR)) == [0.25, 0.5, 0.75, 1.0]


def test_matrix_from_a_ctypes_array_and_a_pointer():
    matrix = (gl.GLdouble * 16)(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1)
    gl.glLoadMatrixd(matrix)
    assert list(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)[3]) == [5, 6, 7, 1]
    gl.glLoadIdentity()
    gl.glLoadMatrixd(ctypes.cast(matrix, ctypes.POINTER(gl.GLdouble)))
    assert list(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)[3]) == [5, 6, 7, 1]


def test_a_null_pointer_is_a_python_error_naming_the_call():
    with pytest.raises(ValueError, match="glColor4fv"):
        gl.glColor4fv(ctypes.POINTER(gl.GLfloat)())


# --- extension and version modules ----------------------------------------------------------

def test_an_alias_is_its_core_function():
    from fixedgl.GL.ARB import vertex_buffer_object as arb_vbo
    from fixedgl.GL.MESA import window_pos

    assert arb_vbo.glGenBuffersARB is gl.glGenBuffers and arb_vbo.glBindBufferARB is gl.glBindBuffer
    assert arb_vbo.GL_ARRAY_BUFFER_ARB == 0x8892  # the Khronos value
    assert bool(window_pos.glWindowPos2iMESA) == hasattr(gl, "glWindowPos2i")


@pytest.mark.parametrize("module, name, core", [
    ("ARB.multitexture", "glActiveTextureARB", "glActiveTexture"),
    ("ARB.vertex_buffer_object", "glBindBufferARB", "glBindBuffer"),
    ("ARB.window_pos", "glWindowPos2iARB", "glWindowPos2i"),
    ("MESA.window_pos", "glWindowPos2iMESA", "glWindowPos2i"),
    ("ARB.point_parameters", "glPointParameterfARB", "glPointParameterf"),
    ("EXT.point_parameters", "glPointParameterfEXT", "glPointParameterf"),
    ("EXT.fog_coord", "glFogCoordfEXT", "glFogCoordf"),
    ("EXT.secondary_color", "glSecondaryColor3fEXT", "glSecondaryColor3f"),
    ("EXT.blend_color", "glBlendColorEXT", "glBlendColor"),
    ("EXT.blend_minmax", "glBlendEquationEXT", "glBlendEquation"),
    ("EXT.blend_func_separate", "glBlendFuncSeparateEXT", "glBlendFuncSeparate"),
    ("ARB.transpose_matrix", "glLoadTransposeMatrixfARB", "glLoadTransposeMatrixf"),
])
def test_extension_functions_alias_their_core_function(module, name, core):
    assert extension_table.MODULES[module][2][name] == core
    stand_in = importlib.import_module(f"fixedgl.GL.{module}")
    if hasattr(gl, core):
        assert getattr(stand_in, name) is getattr(gl, core)
    else:
        assert isinstance(getattr(stand_in, name), NullFunction)


def test_functions_without_a_core_counterpart_are_null():
    from fixedgl.GL.EXT import vertex_array
    from fixedgl.GL.MESA import window_pos

    for function in (vertex_array.glVertexPointerEXT, window_pos.glWindowPos4fMESA):  # extra arguments
        assert isinstance(function, NullFunction) and not function
        with pytest.raises(NullFunctionError, match=function.__name__):
            function(1, 2, 3, 4)
    assert vertex_array.glDrawArraysEXT is gl.glDrawArrays  # same signature as core


def test_null_function_error_is_a_pyopengl_error():
    assert issubclass(NullFunctionError, Error) and issubclass(GLError, Error)
    assert GLError is fixedgl.GLError


def test_absent_core_function_in_a_version_module_is_null(monkeypatch):
    import fixedgl.pyopengl.modules as modules

    monkeypatch.delattr(gl, "glBlendColor")
    module = modules.build("VERSION.GL_1_4", "test_version_1_4")
    assert not module.glBlendColor and not module.glInitGl14VERSION()


def test_module_families_are_the_tables():
    import fixedgl.pyopengl.modules as modules

    assert set(modules.VENDORS) == {key.partition(".")[0] for key in extension_table.MODULES}


def test_version_constants_agree_with_fixedgls_enums():
    """The table (from PyOpenGL's declarations) and fixedgl.constants (from its raw modules) agree."""
    for version in ("GL_1_0", "GL_1_1", "GL_1_2", "GL_1_3", "GL_1_4", "GL_1_5", "GL_2_0", "GL_2_1"):
        _, values, _ = extension_table.MODULES[f"VERSION.{version}"]
        assert {n: v for n, v in values.items() if getattr(constants, n, None) != v} == {}


@pytest.mark.parametrize("name, value", [
    ("ARB.multitexture.GL_TEXTURE0_ARB", 0x84C0), ("ARB.texture_env_combine.GL_COMBINE_ARB", 0x8570),
    ("EXT.rescale_normal.GL_RESCALE_NORMAL_EXT", 0x803A),
    ("SGIS.texture_edge_clamp.GL_CLAMP_TO_EDGE_SGIS", 0x812F),
    ("EXT.blend_color.GL_CONSTANT_COLOR_EXT", 0x8001), ("EXT.fog_coord.GL_FOG_COORDINATE_SOURCE_EXT", 0x8450),
])
def test_extension_constants_have_the_registry_values(name, value):
    key, _, constant = name.rpartition(".")
    assert extension_table.MODULES[key][1][constant] == value


def test_glInit_checks_say_what_fixedgl_provides():  # noqa: N802
    from fixedgl.GL.ARB import shader_objects, vertex_buffer_object
    from fixedgl.GL.EXT import rescale_normal

    assert vertex_buffer_object.glInitVertexBufferObjectARB() is True  # glGenBuffers ... all exist
    assert shader_objects.glInitShaderObjectsARB() is False  # no GLSL
    assert rescale_normal.glInitRescaleNormalEXT() is True  # advertised in GL_EXTENSIONS
    assert gl.glInitGl30VERSION() is False and gl.glInitGl46VERSION() is False


def test_extension_table_is_generated_from_the_installed_pyopengl(tmp_path):
    """Regenerating from the PyOpenGL the table came from gives the committed table."""
    import OpenGL

    if OpenGL.__version__ != extension_table.PYOPENGL_VERSION:
        pytest.skip(f"the table is from PyOpenGL {extension_table.PYOPENGL_VERSION}, {OpenGL.__version__} "
                    "is installed")
    tool = _tool()
    out = tmp_path / "table.py"
    tool.main(out)
    assert out.read_text() == Path(extension_table.__file__).read_text()


def _tool():
    spec = importlib.util.spec_from_file_location("gen_pyopengl_extensions",
                                                  ROOT / "tools" / "gen_pyopengl_extensions.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_generator_reads_pyopengl_31_source(tmp_path):
    """PyOpenGL 3.1 ships its raw modules as source; the generator reads that form too."""
    raw = tmp_path / "ARB" / "multitexture.py"
    raw.parent.mkdir()
    raw.write_text(
        "from OpenGL.constant import Constant as _C\n"
        "_EXTENSION_NAME = 'GL_ARB_multitexture'\n"
        "GL_TEXTURE0_ARB=_C('GL_TEXTURE0_ARB',0x84C0)\n"
        "@_f\n@_p.types(None,_cs.GLenum)\ndef glActiveTextureARB(texture):pass\n"
        "@_f\n@_p.types(None,_cs.GLenum,_cs.GLfloat,_cs.GLfloat)\n"
        "def glMultiTexCoord2fARB(target,s,t):pass\n")
    extension, values, functions = _tool()._read_source(tmp_path, "ARB.multitexture")
    assert extension == "GL_ARB_multitexture" and values == {"GL_TEXTURE0_ARB": 0x84C0}
    assert functions == {"glActiveTextureARB": ("None", "GLenum"),
                         "glMultiTexCoord2fARB": ("None", "GLenum", "GLfloat", "GLfloat")}


# --- OpenGL.arrays ---------------------------------------------------------------------------

def test_array_datatype_class_methods():
    data = np.zeros((3, 4), dtype=np.float32)
    assert ArrayDatatype.arrayByteCount(data) == 48  # PyOpenGL 4.0 gives the same
    assert ArrayDatatype.arrayByteCount((gl.GLfloat * 5)()) == 20
    assert GLfloatArray.asArray([1, 2, 3]).dtype == np.float32
    assert GLuintArray.zeros((3,)).dtype == np.uint32
    assert GLfloatArray.arraySize([[1, 2], [3, 4]]) == 4 and GLfloatArray.dimensions([[1, 2, 3]]) == (1, 3)
    assert ArrayDatatype.arrayToGLType(data) == gl.GL_FLOAT
    assert ArrayDatatype.dataPointer(data) == data.ctypes.data
    pointer = ArrayDatatype.voidDataPointer(data)
    assert isinstance(pointer, ctypes.c_void_p) and pointer.value == data.ctypes.data
    assert pointer.array is data  # kept alive with the pointer
    assert GLfloatArray.typedPointer(data)[0] == 0.0
    assert list(GLubyteArray.asArray(b"ab")) == [97, 98]


def test_array_datatype_rejects_text():
    with pytest.raises(TypeError):
        GLfloatArray.asArray("1 2 3")


def test_vbo_uploads_binds_and_updates():
    data = np.arange(9, dtype=np.float32)
    vbo = VBO(data)
    assert len(vbo) == 9 and vbo.shape == (9,) and bool(vbo)
    vbo.bind()
    assert int(gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING)) == int(vbo) != 0
    stored = np.frombuffer(gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 36), dtype=np.float32)
    assert list(stored) == list(data)
    vbo[3:6] = np.array([7, 7, 7], dtype=np.float32)
    vbo.bind()
    stored = np.frombuffer(gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 36), dtype=np.float32)
    assert list(stored) == [0, 1, 2, 7, 7, 7, 6, 7, 8]
    vbo.unbind()
    assert int(gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING)) == 0
    with vbo:
        assert int(gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING)) == int(vbo)
    assert int(gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING)) == 0
    name = int(vbo)
    assert gl.glIsBuffer(name)
    vbo.delete()
    assert not gl.glIsBuffer(name) and vbo.buffers == []


def test_vbo_as_a_pointer_is_an_offset():
    vbo = VBO(np.zeros((4, 6), dtype=np.float32), usage="GL_STATIC_DRAW_ARB")
    assert vbo.usage == gl.GL_STATIC_DRAW
    vbo.bind()
    gl.glVertexPointer(3, gl.GL_FLOAT, 24, vbo)
    gl.glNormalPointer(gl.GL_FLOAT, 24, vbo + 12)
    assert int(gl.glGetPointerv(gl.GL_VERTEX_ARRAY_POINTER)) == 0
    assert int(gl.glGetPointerv(gl.GL_NORMAL_ARRAY_POINTER)) == 12
    assert (vbo + 12 + 4).offset == 16


def test_vbo_target_by_name():
    vbo = VBO(np.array([0, 1, 2], dtype=np.uint32), target="GL_ELEMENT_ARRAY_BUFFER")
    vbo.bind()
    assert int(gl.glGetIntegerv(gl.GL_ELEMENT_ARRAY_BUFFER_BINDING)) == int(vbo)
    with pytest.raises(ValueError, match="GL_NOT_A_TARGET"):
        VBO(np.zeros(3), target="GL_NOT_A_TARGET")


def test_implemented_functions_are_truthy_and_absent_names_say_what_fixedgl_has():
    assert bool(gl.glGenBuffers) and bool(gl.glBegin) and bool(gl.glColor)
    with pytest.raises(AttributeError, match="fixedgl does not provide fixedgl.GL.glNotAFunction") as raised:
        gl.glNotAFunction  # noqa: B018
    assert raised.value.name == "glNotAFunction" and "PyOpenGL's generic" in str(raised.value)
    from fixedgl.GL import ARB  # a submodule, not an absent name

    assert ARB.__name__ == "fixedgl.GL.ARB"


def test_generic_names_are_recorded_in_display_lists():
    """They call core entry points, so a list being compiled records those calls (GL 2.1 5.4)."""
    name = gl.glGenLists(1)
    gl.glNewList(name, gl.GL_COMPILE)
    gl.glColor(0.0, 1.0, 0.0)
    gl.glTranslate(1.0, 2.0, 3.0)
    gl.glEndList()
    assert list(gl.glGetFloatv(gl.GL_CURRENT_COLOR)) == [1, 1, 1, 1]  # compiled, not executed
    assert list(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)[3]) == [0, 0, 0, 1]
    gl.glCallList(name)
    assert list(gl.glGetFloatv(gl.GL_CURRENT_COLOR)) == [0, 1, 0, 1]
    assert list(gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)[3]) == [1, 2, 3, 1]


def test_every_advertised_extension_is_provided():
    """GL_EXTENSIONS lists no extension whose functions fixedgl lacks (its glInit* check, which
    looks at the functions, says True), and GL_VERSION is the last version fully provided."""
    from fixedgl.api.strings import EXTENSIONS

    fixedgl.make_current(fixedgl.Context(4, 4))
    advertised = gl.glGetString(gl.GL_EXTENSIONS).decode().split()
    assert advertised == list(EXTENSIONS)
    checked = 0
    for name in advertised:
        vendor, _, extension = name[3:].partition("_")
        if importlib.util.find_spec(f"OpenGL.raw.GL.{vendor}.{extension}") is None:
            continue  # PyOpenGL has no module for it
        module = importlib.import_module(f"fixedgl.GL.{vendor}.{extension}")
        checks = [getattr(module, attr) for attr in dir(module) if attr.startswith("glInit")]
        assert checks and all(check() is True for check in checks), name
        checked += 1
    assert checked > 20
    assert gl.glGetString(gl.GL_VERSION).startswith(b"1.5 ")
    assert gl.glInitGl15VERSION() is True
    fixedgl.make_current(None)
