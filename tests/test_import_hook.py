"""The import hook behind ``fixedgl run``: OpenGL.* resolves to fixedgl, unknown names say so."""

from __future__ import annotations

import subprocess
import sys
import textwrap

import pytest

from fixedgl import pyopengl_hook


@pytest.fixture
def hook():
    pyopengl_hook.install()
    yield
    pyopengl_hook.uninstall()


def test_star_imports_resolve_to_fixedgl(hook):
    namespace: dict = {}
    exec("from OpenGL.GL import *\nfrom OpenGL.GLU import *", namespace)
    import fixedgl.GL

    assert namespace["glLightfv"] is fixedgl.GL.glLightfv
    assert namespace["GL_LIGHT0"] == 0x4000
    assert "gluPerspective" in namespace


def test_error_checking_flag_is_shared(hook):
    import OpenGL

    import fixedgl

    OpenGL.ERROR_CHECKING = False
    try:
        assert fixedgl.ERROR_CHECKING is False
        import OpenGL.GL as gl

        gl.glEnable(0x1234)  # recorded, not raised
        assert gl.glGetError() == gl.GL_INVALID_ENUM
    finally:
        OpenGL.ERROR_CHECKING = True


def test_pyopengl_error_class_is_fixedgls(hook):
    from OpenGL.error import GLError

    import fixedgl

    assert GLError is fixedgl.GLError


def test_missing_names_and_modules_are_named(hook):
    import OpenGL.GL

    with pytest.raises(AttributeError, match="fixedgl does not provide OpenGL.GL.glNotAFunction"):
        OpenGL.GL.glNotAFunction  # noqa: B018
    with pytest.raises(ImportError, match="fixedgl does not provide OpenGL.GL.shaders"):
        import OpenGL.GL.shaders  # noqa: F401


def test_uninstall_restores_the_real_pyopengl():
    pyopengl_hook.install()
    pyopengl_hook.uninstall()
    code = "import OpenGL, sys; print(OpenGL.__file__)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert "fixedgl" not in out


def test_run_reports_a_missing_call(tmp_path):
    program = tmp_path / "legacy.py"
    program.write_text(textwrap.dedent("""
        from OpenGL.GL import *
        glEnable(GL_LIGHTING)
        glNotImplementedAnywhere(1)
    """))
    done = subprocess.run([sys.executable, "-m", "fixedgl", "run", str(program)], capture_output=True,
                          text=True)
    assert done.returncode == 3
    assert "calls glNotImplementedAnywhere, which fixedgl does not provide" in done.stderr


def test_run_reports_a_program_that_raises(tmp_path):
    program = tmp_path / "broken.py"
    program.write_text("from OpenGL.GL import *\nraise RuntimeError('boom')\n")
    done = subprocess.run([sys.executable, "-m", "fixedgl", "run", str(program)], capture_output=True,
                          text=True)
    assert done.returncode == 1
    assert "broken.py raised RuntimeError: boom" in done.stderr


def test_run_reports_a_program_that_never_draws(tmp_path):
    program = tmp_path / "idle.py"
    program.write_text("import sys\nfrom OpenGL.GL import *\nglEnable(GL_LIGHTING)\nprint(sys.argv[1:])\n")
    done = subprocess.run([sys.executable, "-m", "fixedgl", "run", str(program), "a", "--frames", "2", "b"],
                          capture_output=True, text=True)
    assert done.returncode == 4
    assert "['a', 'b']" in done.stdout  # the program's own arguments reach it, fixedgl's do not
    assert "finished without drawing a frame" in done.stderr


# --- every import style, through the hook -----------------------------------------------------


def test_from_openGL_import_modules_binds_the_modules(hook):  # noqa: N802
    namespace: dict = {}
    exec("from OpenGL import GL, GLU, GLUT", namespace)
    import fixedgl.GL

    assert namespace["GL"].glBegin is fixedgl.GL.glBegin
    assert namespace["GLU"].gluPerspective is not None
    assert namespace["GLUT"].glutInit is not None


def test_import_as_and_single_names(hook):
    import fixedgl.GL

    namespace: dict = {}
    exec("import OpenGL.GL as gl\nfrom OpenGL.GL import glBegin, GL_QUADS\nimport OpenGL.GLU as glu",
         namespace)
    assert namespace["gl"].glEnd is fixedgl.GL.glEnd
    assert namespace["glBegin"] is fixedgl.GL.glBegin
    assert namespace["GL_QUADS"] == 0x0007
    exec("import OpenGL\nimport OpenGL.GL\nx = OpenGL.GL.glVertex3f", namespace)
    assert namespace["x"] is fixedgl.GL.glVertex3f


def test_pyopengl_flags_have_pyopengls_defaults(hook):
    import OpenGL

    expected = {"ERROR_CHECKING": True, "ERROR_LOGGING": False, "ERROR_ON_COPY": False,
                "ARRAY_SIZE_CHECKING": True, "STORE_POINTERS": True, "CONTEXT_CHECKING": False,
                "FULL_LOGGING": False, "ALLOW_NUMPY_SCALARS": False, "UNSIGNED_BYTE_IMAGES_AS_STRING": True,
                "SIZE_1_ARRAY_UNPACK": True, "FORWARD_COMPATIBLE_ONLY": False, "USE_ACCELERATE": True}
    assert {name: getattr(OpenGL, name) for name in expected} == expected
    assert isinstance(OpenGL.__version__, str) and OpenGL.__version__.startswith("3.")
    OpenGL.FULL_LOGGING = True  # accepted like PyOpenGL's
    assert OpenGL.FULL_LOGGING is True


def test_flags_match_the_installed_pyopengl():
    """The defaults of every flag the installed PyOpenGL has (read in a clean process, no hook)."""
    code = ("import json, OpenGL; print(json.dumps({k: getattr(OpenGL, k) for k in dir(OpenGL) "
            "if k.isupper() and isinstance(getattr(OpenGL, k), bool)}))")
    env = {k: v for k, v in __import__("os").environ.items() if not k.startswith("PYOPENGL_")}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env)
    real = __import__("json").loads(out.stdout)
    ours = {k: v for k, v in pyopengl_hook.FLAGS.items() if k in real}
    assert ours == {k: real[k] for k in ours}
    assert set(real) <= set(pyopengl_hook.FLAGS) | {"MODULE_ANNOTATIONS", "TYPE_ANNOTATIONS"}


def test_flag_environment_variables_are_read(hook, monkeypatch):
    monkeypatch.setenv("PYOPENGL_FULL_LOGGING", "true")
    monkeypatch.setenv("PYOPENGL_STORE_POINTERS", "0")
    pyopengl_hook.uninstall()
    pyopengl_hook.install()  # a fresh OpenGL package reads the environment
    import OpenGL

    assert OpenGL.FULL_LOGGING is True and OpenGL.STORE_POINTERS is False


def test_error_checking_set_directly_on_fixedgl_is_seen_by_openGL(hook):  # noqa: N802
    import OpenGL

    import fixedgl

    fixedgl.ERROR_CHECKING = False
    assert OpenGL.ERROR_CHECKING is False
    fixedgl.ERROR_CHECKING = True
    assert OpenGL.ERROR_CHECKING is True


def test_installs_nest(hook):
    import OpenGL.GL

    pyopengl_hook.install()  # a tool looking names up while a program runs under the hook
    pyopengl_hook.uninstall()
    import OpenGL

    assert sys.modules["OpenGL.GL"] is OpenGL.GL and OpenGL.GL.__name__ == "OpenGL.GL"
    assert hasattr(OpenGL.GL, "_fixedgl_target")  # still fixedgl's


def test_uninstall_restores_error_checking():
    import fixedgl

    pyopengl_hook.install()
    import OpenGL

    OpenGL.ERROR_CHECKING = False
    pyopengl_hook.uninstall()
    assert fixedgl.ERROR_CHECKING is True


def test_pyopengl_helper_modules(hook):
    import ctypes

    from OpenGL import _bytes, constants, error, extensions
    from OpenGL.arrays import ArrayDatatype, GLfloatArray, vbo

    assert constants.GLfloat is ctypes.c_float and constants.GL_TRUE == 1
    assert _bytes.as_8_bit("abc") == b"abc"
    assert issubclass(error.NullFunctionError, error.Error)
    assert ArrayDatatype.arrayByteCount(GLfloatArray.asArray([1, 2, 3])) == 12
    assert callable(vbo.VBO) and callable(extensions.hasGLExtension)


def test_glu_and_glut_submodules(hook):
    namespace: dict = {}
    exec("from OpenGL.GL.images import glTexImage2Dub\n"
         "from OpenGL.GLUT.freeglut import glutLeaveMainLoop\n"
         "from OpenGL.GLUT.fonts import GLUT_BITMAP_9_BY_15\n"
         "from OpenGL.GLU.quadrics import gluNewQuadric", namespace)
    import fixedgl.GLU
    import fixedgl.GLUT

    assert namespace["glutLeaveMainLoop"] is fixedgl.GLUT.glutLeaveMainLoop
    assert namespace["GLUT_BITMAP_9_BY_15"] is fixedgl.GLUT.GLUT_BITMAP_9_BY_15
    assert namespace["gluNewQuadric"] is fixedgl.GLU.gluNewQuadric


def test_extension_modules_import_in_every_style(hook):
    namespace: dict = {}
    exec("from OpenGL.GL.ARB.multitexture import *\n"
         "from OpenGL.GL.EXT.rescale_normal import GL_RESCALE_NORMAL_EXT\n"
         "import OpenGL.GL.ARB.vertex_buffer_object as vbo_ext\n"
         "from OpenGL.GL.VERSION.GL_1_5 import glBindBuffer\n"
         "from OpenGL.GL import ARB", namespace)
    assert namespace["GL_TEXTURE0_ARB"] == 0x84C0  # ARB_multitexture's enum
    assert namespace["GL_RESCALE_NORMAL_EXT"] == 0x803A
    assert hasattr(namespace["vbo_ext"], "glGenBuffersARB")
    assert namespace["ARB"].multitexture.GL_TEXTURE1_ARB == 0x84C1


@pytest.mark.parametrize("module, why", [
    ("OpenGL.GL.shaders", "GLSL shaders are not part of fixedgl"),
    ("OpenGL.GL.ARB.no_such_extension", "fixedgl does not provide OpenGL.GL.ARB.no_such_extension"),
    ("OpenGL.GL.NV.fence", "fixedgl does not provide OpenGL.GL.NV;"),  # the vendor package already
    ("OpenGL.GL.VERSION.GL_3_0", "fixedgl does not provide OpenGL.GL.VERSION.GL_3_0"),
    ("OpenGL.platform", "fixedgl does not provide OpenGL.platform"),
    ("OpenGL.GLU.glunurbs", "GLU NURBS are not implemented"),
    ("OpenGL.raw.GL.VERSION.GL_1_1", "raw ctypes bindings have no stand-in"),
])
def test_absent_modules_fail_at_import_naming_them(hook, module, why):
    with pytest.raises(ImportError, match=why) as raised:
        __import__(module)
    assert "OpenGL.GL.VERSION.GL_1_0 .. GL_2_1" in str(raised.value)  # what fixedgl covers


def test_the_tessellator_module_is_glus(hook):
    from OpenGL.GLU.tess import gluNewTess, gluTessVertex

    import fixedgl.GLU

    assert gluNewTess is fixedgl.GLU.gluNewTess and gluTessVertex is fixedgl.GLU.gluTessVertex


def test_absent_package_attribute_is_named(hook):
    import OpenGL

    with pytest.raises(AttributeError, match="fixedgl does not provide OpenGL.not_a_flag"):
        OpenGL.not_a_flag  # noqa: B018


def test_run_reports_a_null_extension_function(tmp_path):
    program = tmp_path / "null.py"
    program.write_text("from OpenGL.GL.EXT.vertex_array import *\n"
                       "glVertexPointerEXT(3, 0x1406, 0, 0, None)\n")
    done = subprocess.run([sys.executable, "-m", "fixedgl", "run", str(program)], capture_output=True,
                          text=True)
    assert done.returncode == 3
    assert "calls glVertexPointerEXT, which fixedgl does not provide" in done.stderr


def test_run_reports_a_missing_attribute_of_a_module(tmp_path):
    program = tmp_path / "attr.py"
    program.write_text("from OpenGL import GL\nGL.glNotAFunction(1)\n")
    done = subprocess.run([sys.executable, "-m", "fixedgl", "run", str(program)], capture_output=True,
                          text=True)
    assert done.returncode == 3
    assert "calls glNotAFunction, which fixedgl does not provide" in done.stderr
