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
