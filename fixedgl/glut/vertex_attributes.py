"""glutSetVertexAttrib*: the shader attribute locations freeglut's shapes would use (kept only)."""

from __future__ import annotations

from fixedgl.glut.session import STATE


def glutSetVertexAttribCoord3(attribute: int) -> None:
    """Accepted; fixedgl has no shaders, so the shapes always use the fixed-function arrays."""
    STATE.vertex_attributes["coord"] = int(attribute)


def glutSetVertexAttribNormal(attribute: int) -> None:
    STATE.vertex_attributes["normal"] = int(attribute)


def glutSetVertexAttribTexCoord2(attribute: int) -> None:
    STATE.vertex_attributes["texcoord"] = int(attribute)


__all__ = [name for name in dir() if name.startswith("glut")]
