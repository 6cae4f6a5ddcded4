"""A software GL context: the state of one GL machine, and which context is current.

A default context is created and made current when fixedgl is imported, so a legacy program
needs no set-up call. ``Context()`` creates another; ``make_current()`` switches to it (per
thread, falling back to the process-wide default).
"""

from __future__ import annotations

import threading
from dataclasses import replace

import numpy as np

from fixedgl import constants as gl
from fixedgl.errors import ErrorFlag
from fixedgl.matrices import MatrixStack
from fixedgl.pipeline.arrays import ClientArrays
from fixedgl.pipeline.batch import ImmediateBatch, RasterSink
from fixedgl.pipeline.state import (
    MAX_CLIP_PLANES,
    DisplayLists,
    FeedbackState,
    SelectionState,
    ViewportState,
)
from fixedgl.raster.rasterizer import Rasterizer
from fixedgl.raster.state import (
    ColorBufferState,
    DepthBufferState,
    LineState,
    PixelStoreState,
    PointState,
    ScissorState,
    TextureBindings,
    TextureEnvState,
)
from fixedgl.raster.textures import TextureObjects
from fixedgl.state import (
    CAPABILITIES,
    MAX_MODELVIEW_STACK_DEPTH,
    MAX_PROJECTION_STACK_DEPTH,
    MAX_TEXTURE_STACK_DEPTH,
    CurrentState,
    LightingState,
    MaterialState,
    PolygonState,
    Vec4,
)


class Context:
    """The complete state of one fixedgl GL context."""

    def __init__(self, width: int = 640, height: int = 480) -> None:
        self.width, self.height = width, height
        self.lighting = LightingState()
        self.current = CurrentState()
        self.enabled: dict[int, bool] = dict(CAPABILITIES)
        self.polygon = PolygonState()
        self.matrix_mode: int = gl.GL_MODELVIEW
        self.stacks: dict[int, MatrixStack] = {
            gl.GL_MODELVIEW: MatrixStack(MAX_MODELVIEW_STACK_DEPTH),
            gl.GL_PROJECTION: MatrixStack(MAX_PROJECTION_STACK_DEPTH),
            gl.GL_TEXTURE: MatrixStack(MAX_TEXTURE_STACK_DEPTH),
        }
        self.errors = ErrorFlag()
        self.attrib_stack: list[list[tuple[int, object]]] = []
        self.begin_mode: int | None = None
        self.immediate: ImmediateBatch | None = None  # the primitive being specified
        self.immediate_materials: tuple[MaterialState, MaterialState] | None = None  # at its glBegin
        self.viewport = ViewportState(width=width, height=height)
        self.clip_planes: list[tuple[float, float, float, float]] = [(0.0, 0.0, 0.0, 0.0)] * MAX_CLIP_PLANES
        self.render_mode: int = gl.GL_RENDER
        self.feedback = FeedbackState()
        self.selection = SelectionState()
        self.lists = DisplayLists()
        self.arrays = ClientArrays()
        # Rasterizer state (fixedgl.raster.state) and texture objects.
        self.color_buffer = ColorBufferState()
        self.depth_buffer = DepthBufferState()
        self.scissor = ScissorState(box=(0, 0, width, height))
        self.point = PointState()
        self.line = LineState()
        self.texture_env = TextureEnvState()
        self.texture_bindings = TextureBindings()
        self.pixel_store = PixelStoreState()
        self.textures = TextureObjects()
        # Where GL_RENDER sends rasterizable primitives: the software rasterizer by default
        # (a framebuffer of width x height); None discards them.
        self.raster: RasterSink | None = Rasterizer(self, width, height)
        # Bumped by every change the lighting result depends on; lets callers cache lit results.
        self.version = 0

    # --- convenience views -------------------------------------------------------------------
    @property
    def modelview(self) -> np.ndarray:
        return self.stacks[gl.GL_MODELVIEW].top

    @property
    def projection(self) -> np.ndarray:
        return self.stacks[gl.GL_PROJECTION].top

    @property
    def current_stack(self) -> MatrixStack:
        return self.stacks[self.matrix_mode]

    @property
    def in_begin_end(self) -> bool:
        return self.begin_mode is not None

    def touch(self) -> None:
        self.version += 1

    # --- color material: the one place current color flows into the material --------------
    def set_current_color(self, rgba: Vec4) -> None:
        self.current = self.current._replace(color=rgba)
        # Inside glBegin/glEnd the tracked terms come from each vertex's color; the material
        # records are brought up to date once, at glEnd.
        if self.enabled[gl.GL_COLOR_MATERIAL] and self.begin_mode is None:
            self.apply_color_material()
        self.touch()

    def apply_color_material(self) -> None:
        """Copy the current color into every material term GL_COLOR_MATERIAL tracks."""
        tracking = self.lighting.color_material
        for face in ("front", "back"):
            terms = tracking.tracked(face)
            if terms:
                material = getattr(self.lighting, face)
                changes = {term: self.current.color for term in terms}
                setattr(self.lighting, face, replace(material, **changes))

    # --- the lighting evaluator, on this context's state ------------------------------------
    def light(self, vertices, normals=None, colors=None, *, precision: str = "float32"):
        """Light object-space vertices with this context's state; see :func:`fixedgl.light`."""
        from fixedgl.lighting import light_arrays

        return light_arrays(self, vertices, normals, colors, precision=precision)

    def make_current(self) -> Context:
        make_current(self)
        return self


_default = Context()
_local = threading.local()


def current_context() -> Context:
    """The context GL calls on this thread go to."""
    return getattr(_local, "context", None) or _default


def make_current(context: Context | None) -> None:
    """Make ``context`` current on this thread (None: back to the process-wide default)."""
    _local.context = context


def default_context() -> Context:
    return _default
