"""A software GL context: the state of one GL machine, and which context is current.

A default context is created and made current when fixedgl is imported, so a legacy program
needs no set-up call. ``Context()`` creates another; ``make_current()`` switches to it (per
thread, falling back to the process-wide default).
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import replace
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl.errors import ErrorFlag
from fixedgl.matrices import MatrixStack
from fixedgl.pipeline.arrays import ClientArrays
from fixedgl.pipeline.batch import ImmediateBatch, RasterSink, VertexBatch, merge_batches
from fixedgl.pipeline.buffers import BufferBindings, BufferObjects
from fixedgl.pipeline.evaluator_state import EvalGrid, EvaluatorMaps
from fixedgl.pipeline.queries import QueryObjects
from fixedgl.pipeline.state import (
    MAX_CLIP_PLANES,
    DisplayLists,
    FeedbackState,
    SelectionState,
    ViewportState,
)
from fixedgl.raster.pixel_state import PixelMapState, PixelTransferState, RasterPositionState
from fixedgl.raster.rasterizer import Rasterizer
from fixedgl.raster.state import (
    ACCUM_BITS,
    STENCIL_BITS,
    TEXTURE_UNIT_CAPABILITIES,
    AccumState,
    ColorBufferState,
    DepthBufferState,
    FogState,
    HintState,
    LineState,
    MultisampleState,
    PixelStoreState,
    PointState,
    PolygonStippleState,
    ScissorState,
    StencilState,
    TextureUnitState,
)
from fixedgl.raster.textures import TextureObjects
from fixedgl.state import (
    CAPABILITIES,
    LIGHTING_INPUT_CAPABILITIES,
    MAX_MODELVIEW_STACK_DEPTH,
    MAX_PROJECTION_STACK_DEPTH,
    MAX_TEXTURE_STACK_DEPTH,
    MAX_TEXTURE_UNITS,
    CurrentState,
    LightingState,
    MaterialState,
    PolygonState,
    Vec4,
)

_LIGHTING_INPUTS = frozenset(LIGHTING_INPUT_CAPABILITIES)


class Capabilities(dict):
    """The glEnable table. Setting a capability the lighting result reads to a new value calls
    ``on_change`` (the context's :meth:`Context.touch`), however the table is written.

    Each texture unit has its own TEXTURE_UNIT_CAPABILITIES (GL_TEXTURE_2D, GL_TEXTURE_GEN_S, ...):
    they are stored under ``(unit, capability)`` keys, and the bare capability reads and writes
    the one of the active unit (``active_unit()``), as glEnable and glIsEnabled do. Saving the
    items saves every unit's."""

    def __init__(self, initial: dict[int, bool], on_change: Callable[[], None],
                 active_unit: Callable[[], int] = lambda: 0) -> None:
        super().__init__({cap: on for cap, on in initial.items() if cap not in TEXTURE_UNIT_CAPABILITIES})
        for unit in range(MAX_TEXTURE_UNITS):
            super().update({(unit, cap): initial.get(cap, False) for cap in TEXTURE_UNIT_CAPABILITIES})
        self._on_change = on_change
        self._active_unit = active_unit

    def __getitem__(self, cap: Any) -> bool:
        if cap in TEXTURE_UNIT_CAPABILITIES:
            cap = (self._active_unit(), int(cap))
        return super().__getitem__(cap)

    def __setitem__(self, cap: Any, value: bool) -> None:
        if cap in TEXTURE_UNIT_CAPABILITIES:
            cap = (self._active_unit(), int(cap))
        elif cap in _LIGHTING_INPUTS and self.get(cap) != value:
            self._on_change()
        super().__setitem__(cap, value)

    def update(self, *args: Any, **kwargs: Any) -> None:  # type: ignore[override]
        for cap, value in dict(*args, **kwargs).items():
            self[cap] = value


class Context:
    """The complete state of one fixedgl GL context.

    Its window has an RGBA8 color buffer and a 24-bit depth buffer; ``stencil`` and ``accum``
    choose whether it also has an 8-bit stencil buffer and a 16-bit accumulation buffer (by
    default it has both, as the OSMesa context fixedgl is compared with). ``double_buffered``
    makes GL_DOUBLEBUFFER true and GL_BACK the initial draw and read buffer (GL 2.1 table 6.21);
    fixedgl draws front and back into its one color buffer.
    """

    def __init__(self, width: int = 640, height: int = 480, *, stencil: bool = True,
                 accum: bool = True, double_buffered: bool = False) -> None:
        # The two parts of :attr:`version`; set first, the setters below bump them.
        self.lighting_version = 0
        self.attribute_version = 0
        self.width, self.height = width, height
        self.stencil_bits = STENCIL_BITS if stencil else 0
        self.accum_bits = ACCUM_BITS if accum else 0
        self.double_buffered = double_buffered
        window_buffer = gl.GL_BACK if double_buffered else gl.GL_FRONT
        self._lighting = LightingState()
        self._current = CurrentState()
        # Texture units (GL 1.3): the active unit glActiveTexture selects, set before the enables.
        self.active_texture = 0  # (the client active texture unit is in self.arrays)
        self.enabled: dict[int, bool] = Capabilities(CAPABILITIES, self.touch, lambda: self.active_texture)
        self.polygon = PolygonState()
        self.matrix_mode: int = gl.GL_MODELVIEW
        self.stacks: dict[int, MatrixStack] = {
            gl.GL_MODELVIEW: MatrixStack(MAX_MODELVIEW_STACK_DEPTH),
            gl.GL_PROJECTION: MatrixStack(MAX_PROJECTION_STACK_DEPTH),
        }
        # One texture matrix stack per unit; ``stacks[GL_TEXTURE]`` is the active unit's.
        self.texture_stacks = tuple(MatrixStack(MAX_TEXTURE_STACK_DEPTH) for _ in range(MAX_TEXTURE_UNITS))
        self.stacks[gl.GL_TEXTURE] = self.texture_stacks[0]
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
        # Buffer objects, occlusion queries and the client attribute stack (fixedgl.pipeline.buffers,
        # fixedgl.api.occlusion, fixedgl.api.client_attrib).
        self.buffers = BufferObjects()
        self.buffer_bindings = BufferBindings()
        self.queries = QueryObjects()
        self.client_attrib_stack: list[list[tuple[int, object]]] = []
        # Rasterizer state (fixedgl.raster.state) and texture objects.
        self.color_buffer = ColorBufferState(draw_buffer=window_buffer)
        self.depth_buffer = DepthBufferState()
        self.scissor = ScissorState(box=(0, 0, width, height))
        self.point = PointState()
        self.line = LineState()
        # Per-fragment and framebuffer state of its own attribute groups (fixedgl.api.fog, hints,
        # stencil, accum, framebuffer, rasterization); the read buffer is GL_PIXEL_MODE_BIT's.
        self.hints = HintState()
        self.fog = FogState()
        self.stencil = StencilState()
        self.accum = AccumState()
        self.multisample = MultisampleState()
        self.polygon_stipple = PolygonStippleState()
        self.read_buffer: int = window_buffer
        # Per texture unit: bindings, environment, coordinate generation (replaced as a whole).
        self.texture_units: tuple[TextureUnitState, ...] = (TextureUnitState(),) * MAX_TEXTURE_UNITS
        self.pixel_store = PixelStoreState()
        # The raster position (GL_CURRENT_BIT) and pixel transfer, maps and zoom (GL_PIXEL_MODE_BIT),
        # fixedgl.raster.pixel_state.
        self.raster_position = RasterPositionState()
        self.pixel_transfer = PixelTransferState()
        self.pixel_maps = PixelMapState()
        self.textures = TextureObjects()
        # Evaluators (fixedgl.pipeline.evaluator_state): every map's control points, and the grids.
        self.eval_maps = EvaluatorMaps()
        self.eval_grid = EvalGrid()
        # Where GL_RENDER sends rasterizable primitives: the software rasterizer by default
        # (a framebuffer of width x height); None discards them.
        self.raster: RasterSink | None = Rasterizer(self, width, height)
        # Immediate-mode primitives glEnd has not drawn yet (see :meth:`flush_vertices`).
        self.deferred_draws: list[VertexBatch] = []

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
    def client_active_texture(self) -> int:
        """glClientActiveTexture's unit: client array state, kept with the arrays it selects."""
        return self.arrays.client_active_texture

    @client_active_texture.setter
    def client_active_texture(self, unit: int) -> None:
        self.arrays.client_active_texture = unit

    @property
    def in_begin_end(self) -> bool:
        return self.begin_mode is not None

    # --- the lighting version ---------------------------------------------------------------
    # ``version`` moves with every change of the state the per-vertex lighting result reads,
    # other than the modelview. It has two parts: ``lighting_version``, bumped when the lighting
    # records are replaced (``lighting`` is immutable, replaced as a whole), when an enable of
    # LIGHTING_INPUT_CAPABILITIES (GL_LIGHTING, GL_LIGHTi, GL_COLOR_MATERIAL, GL_NORMALIZE,
    # GL_RESCALE_NORMAL) changes, and when the current secondary color changes; and
    # ``attribute_version``, bumped when the current color or normal changes (they feed vertices
    # that do not give their own). Both are bumped where the state is written (the setters below
    # and :class:`Capabilities`), so no entry point can forget it. Writing an equal value may bump
    # them too; an unchanged version always means an unchanged state. The modelview is left out
    # on purpose: frame loops reload it every frame, and it is 16 numbers to compare (light
    # positions are stored in eye space when they are set, so lighting depends on the modelview
    # at draw time only through the normal matrix and the eye positions). A cache of lit results
    # keys on the version and the modelview (see :mod:`fixedgl.pipeline.reuse`).
    @property
    def version(self) -> int:
        return self.lighting_version + self.attribute_version

    def touch(self) -> None:
        """Bump :attr:`version` (as if the lighting state had changed: invalidates cached lit results)."""
        self.lighting_version += 1

    @property
    def lighting(self) -> LightingState:
        return self._lighting

    @lighting.setter
    def lighting(self, value: LightingState) -> None:
        if value is not self._lighting:
            self._lighting = value
            self.lighting_version += 1

    @property
    def current(self) -> CurrentState:
        return self._current

    @current.setter
    def current(self, value: CurrentState) -> None:
        old, self._current = self._current, value
        if value.color is not old.color or value.normal is not old.normal:
            self.attribute_version += 1
        if value.secondary_color is not old.secondary_color:
            self.lighting_version += 1

    # --- color material: the one place current color flows into the material --------------
    # The per-vertex attributes, set without the general setter's comparisons (a call each).
    def set_current_normal(self, normal: tuple[float, float, float]) -> None:
        self._current = self._current.with_normal(normal)
        self.attribute_version += 1

    def set_current_texture_coords(self, coords: Vec4) -> None:
        self._current = self._current.with_texture_coords(coords)

    def set_current_color(self, rgba: Vec4) -> None:
        self._current = self._current.with_color(rgba)
        self.attribute_version += 1
        # Inside glBegin/glEnd the tracked terms come from each vertex's color; the material
        # records are brought up to date once, at glEnd.
        if self.begin_mode is None and self.enabled[gl.GL_COLOR_MATERIAL]:
            self.apply_color_material()

    def apply_color_material(self) -> None:
        """Copy the current color into every material term GL_COLOR_MATERIAL tracks."""
        tracking = self.lighting.color_material
        faces = {}
        for face in ("front", "back"):
            terms = tracking.tracked(face)
            if terms:
                material = getattr(self.lighting, face)
                faces[face] = replace(material, **{term: self.current.color for term in terms})
        if faces:
            self.lighting = replace(self.lighting, **faces)

    # --- the lighting evaluator, on this context's state ------------------------------------
    def light(self, vertices, normals=None, colors=None, *, precision: str = "float32"):
        """Light object-space vertices with this context's state; see :func:`fixedgl.light`."""
        from fixedgl.lighting import light_arrays

        return light_arrays(self, vertices, normals, colors, precision=precision)

    # --- immediate-mode primitives drawn together -------------------------------------------
    # As Mesa's vbo_exec module does, glEnd of a polygon primitive only queues its vertices;
    # consecutive primitives with no state change between them are drawn as one batch. Every
    # entry point other than glBegin, glEnd and the per-vertex attribute commands first draws the
    # queue (``EntryPoint.flushes_vertices``), as do a finished frame and ``fixedgl.image``.
    MAX_DEFERRED_VERTICES = 1 << 18

    def defer_draw(self, batch: VertexBatch) -> None:
        """Queue ``batch`` (polygon primitives, no per-vertex materials) to be drawn with the next."""
        self.deferred_draws.append(batch)
        if sum(len(b) for b in self.deferred_draws) >= self.MAX_DEFERRED_VERTICES:
            self.flush_vertices()

    def flush_vertices(self) -> None:
        """Draw the queued immediate-mode primitives, as one batch where they can be one."""
        if not self.deferred_draws:
            return
        from fixedgl.pipeline.output import draw_batch

        queued, self.deferred_draws = self.deferred_draws, []
        merged = merge_batches(queued) if len(queued) > 1 else None
        for batch in queued if merged is None else [merged]:
            draw_batch(self, batch)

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
