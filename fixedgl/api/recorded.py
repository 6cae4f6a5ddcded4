"""glBegin/glEnd blocks of a display list, recorded as vertex batches (as Mesa's vbo_save does).

A list compiled from immediate mode would replay every glVertex, glNormal and glColor through
its entry point on each glCallList, and draw a new batch each time. At glEndList every block
``glBegin ... glEnd`` of the list made only of per-vertex commands (glVertex*, glColor*,
glNormal*, glTexCoord*, glEdgeFlag*) becomes one :class:`RecordedPrimitive`, which draws the
same vertices as one batch and leaves the state as the commands would:

* each vertex has the attributes that were current at it; those given before the block's first
  glColor (glNormal, ...) take the value current when the list is called;
* afterwards the current color, normal, texture coordinates and edge flag are the last ones the
  block gave, and GL_COLOR_MATERIAL copies the current color into the material, as glEnd does.

Consecutive blocks of polygon primitives with no other command between them draw as one batch
(a :class:`RecordedRun`; ``VertexBatch.runs`` keeps each primitive's mode and vertices), as
Mesa's vbo_save merges them: a sphere of 96 strips is one batch, not 96.

The batches are immutable (``VertexBatch.static``), so their lit colors are reused while the
state is unchanged (:mod:`fixedgl.pipeline.reuse`). Blocks with anything else inside
(glMaterial, glCallList, a command GL forbids there), with an argument the commands reject, or
with an invalid mode stay commands; a block called while a primitive is already open (glCallList
between glBegin and glEnd) replays its commands, errors included. ``RECORD_PRIMITIVES = False``
keeps every block as commands.
"""

from __future__ import annotations

import pickle
from typing import Any

import numpy as np

from fixedgl import constants as gl
from fixedgl.api.current import COLOR_FUNCTIONS, NORMAL_FUNCTIONS, TEXCOORD_FUNCTIONS
from fixedgl.api.immediate import VERTEX_FUNCTIONS, glBegin, glEdgeFlag, glEdgeFlagv, glEnd, primitive_mode
from fixedgl.context import Context
from fixedgl.pipeline.assembly import POLYGON_MODES
from fixedgl.pipeline.batch import ImmediateBatch, VertexBatch, merge_batches
from fixedgl.pipeline.output import draw_batch
from fixedgl.state import CurrentState

RECORD_PRIMITIVES = True
MERGE_PRIMITIVES = True  # False: each recorded block is its own batch
CURRENT_ATTRIBUTE_COMMANDS = frozenset([*COLOR_FUNCTIONS.values(), *NORMAL_FUNCTIONS.values(),
                                        *TEXCOORD_FUNCTIONS.values(), glEdgeFlag, glEdgeFlagv])
PER_VERTEX = frozenset([*VERTEX_FUNCTIONS.values(), *CURRENT_ATTRIBUTE_COMMANDS])
# (CurrentState field, width, dtype) of the attributes a vertex records.
ATTRIBUTES = (("color", 4, np.float64), ("normal", 3, np.float64), ("texture_coords", 4, np.float64),
              ("edge_flag", None, bool))
MAX_VARIANTS = 8  # batches kept per block for different values current at the call

Command = tuple[Any, tuple[Any, ...]]


class _Unset:
    """Stands for "the value current when the list is called" in the dry run."""

    def __repr__(self) -> str:
        return "<current at the call>"


UNSET = CurrentState(color=_Unset(), secondary_color=_Unset(), normal=_Unset(),  # type: ignore[arg-type]
                     texture_coords=_Unset(), edge_flag=_Unset())  # type: ignore[arg-type]


def record_primitives(commands: list[Command]) -> list[Command]:
    """``commands`` with each block of per-vertex commands replaced by a RecordedPrimitive."""
    if not RECORD_PRIMITIVES:
        return commands
    result: list[Command] = []
    scratch: Context | None = None
    i = 0
    while i < len(commands):
        if commands[i][0] is glBegin:
            end = i + 1
            while end < len(commands) and commands[end][0] in PER_VERTEX:
                end += 1
            if end < len(commands) and commands[end][0] is glEnd:
                scratch = scratch or Context(1, 1)
                recorded = RecordedPrimitive.record(scratch, commands[i:end + 1])
                if recorded is not None:
                    result.append((recorded, ()))
                    i = end + 1
                    continue
        result.append(commands[i])
        i += 1
    return _merged(result) if MERGE_PRIMITIVES else result


def _merged(commands: list[Command]) -> list[Command]:
    """``commands`` with each run of recorded polygon primitives, and the current-attribute
    commands between them (glNormal before a cap, glColor between strips), made one command."""
    result: list[Command] = []
    scratch: Context | None = None
    run: list[RecordedPrimitive | CurrentChange] = []

    def close_run() -> None:
        trailing = []
        while run and isinstance(run[-1], CurrentChange):
            trailing.insert(0, run.pop())
        if sum(isinstance(item, RecordedPrimitive) for item in run) > 1:
            result.append((RecordedRun(run), ()))
        else:
            result.extend(item.command for item in run)
        result.extend(item.command for item in trailing)
        run.clear()

    for command in commands:
        recorded = command[0]
        if isinstance(recorded, RecordedPrimitive) and recorded.mode in POLYGON_MODES:
            run.append(recorded)
            continue
        if recorded in CURRENT_ATTRIBUTE_COMMANDS and run:
            scratch = scratch or Context(1, 1)
            change = CurrentChange.record(scratch, command)
            if change is not None:
                run.append(change)
                continue
        close_run()
        result.append(command)
    close_run()
    return result


class CurrentChange:
    """A glColor / glNormal / glTexCoord / glEdgeFlag outside glBegin/glEnd, inside a run."""

    def __init__(self, command: Command, final: dict[str, Any]) -> None:
        self.command = command
        self.final = final

    @staticmethod
    def record(scratch: Context, command: Command) -> CurrentChange | None:
        """The attribute the command sets, or None if it rejects its arguments."""
        scratch.current = UNSET
        try:
            command[0].impl(scratch, *command[1])
        except Exception:  # noqa: BLE001 - it fails on each call, as a command
            return None
        final = {name: getattr(scratch.current, name) for name, _, _ in ATTRIBUTES
                 if not isinstance(getattr(scratch.current, name), _Unset)}
        return CurrentChange(command, final)


class RecordedPrimitive:
    """One glBegin/glEnd block of a display list as a batch; ``execute`` is its command."""

    def __init__(self, commands: list[Command], mode: int, positions: np.ndarray,
                 columns: dict[str, tuple[int, np.ndarray]], final: dict[str, Any]) -> None:
        self.commands = commands  # what it was recorded from (replayed inside an open primitive)
        self.mode = mode
        self.positions = positions
        # per attribute: (leading vertices taking the value current at the call, the others' values)
        self.columns = columns
        self.final = final  # the attributes the block leaves current (those it set)
        self.variants: dict[bytes, VertexBatch] = {}
        self.last: tuple[tuple[Any, ...], VertexBatch] | None = None  # the values last called with

    def __repr__(self) -> str:
        return f"<recorded primitive: mode {self.mode}, {len(self.positions)} vertices>"

    @property
    def command(self) -> Command:
        """This block as the command of a display list."""
        return (self, ())

    @staticmethod
    def record(scratch: Context, commands: list[Command]) -> RecordedPrimitive | None:
        """Run the block's commands on a scratch context: the vertices and attributes they give,
        or None if a command rejects its arguments (it then fails on each call, as it should)."""
        scratch.current = UNSET
        try:
            mode = primitive_mode(*commands[0][1])
            scratch.begin_mode, scratch.immediate = mode, ImmediateBatch(mode)
            for command, args in commands[1:-1]:
                command.impl(scratch, *args)
        except Exception:  # noqa: BLE001 - whatever a command raises, it raises again on each call
            return None
        finally:
            scratch.begin_mode = None
        recorded = scratch.immediate
        scratch.immediate = None
        assert recorded is not None
        count = len(recorded.positions)
        positions = np.array(recorded.positions, dtype=np.float64).reshape(count, 4)
        columns = {}
        for name, width, dtype in ATTRIBUTES:
            values = [getattr(a, name) for a in recorded.attributes]
            unset = next((k for k, v in enumerate(values) if not isinstance(v, _Unset)), count)
            shape = (count - unset, width) if width else (count - unset,)
            columns[name] = (unset, np.array(values[unset:], dtype=dtype).reshape(shape))
        final = {name: getattr(scratch.current, name) for name, _, _ in ATTRIBUTES
                 if not isinstance(getattr(scratch.current, name), _Unset)}
        return RecordedPrimitive(list(commands), mode, positions, columns, final)

    def batch(self, current: CurrentState) -> VertexBatch:
        """The block's vertices when ``current`` holds the attributes current at the call."""
        at_call = tuple(getattr(current, name) for name, _, _ in ATTRIBUTES if self.columns[name][0])
        if self.last is not None and all(a is b for a, b in zip(at_call, self.last[0])):
            return self.last[1]  # the same values (the same objects: nothing was set since)
        key = pickle.dumps(at_call)  # exact: 0.0 and -0.0 are different calls
        batch = self.variants.get(key)
        if batch is None:
            if len(self.variants) >= MAX_VARIANTS:
                self.variants.pop(next(iter(self.variants)))
            batch = self.variants[key] = self._build(current)
        self.last = (at_call, batch)
        return batch

    def _build(self, current: CurrentState) -> VertexBatch:
        arrays = {}
        for name, width, dtype in ATTRIBUTES:
            unset, tail = self.columns[name]
            if unset:
                value = np.array(getattr(current, name), dtype=dtype)
                head = np.broadcast_to(value, (unset, width) if width else (unset,))
                tail = np.concatenate([head, tail])
            arrays[name] = tail
        return VertexBatch(mode=self.mode, positions=self.positions, normals=arrays["normal"],
                           colors=arrays["color"], texcoords=arrays["texture_coords"],
                           edge_flags=arrays["edge_flag"]).freeze()

    def execute(self, ctx: Context, args: tuple[Any, ...]) -> None:
        if ctx.begin_mode is not None:  # a primitive is open: the commands, with their errors
            for command, command_args in self.commands:
                command.execute(ctx, command_args)
            return
        batch = self.batch(ctx.current)
        _finish(ctx, self.final)
        draw_batch(ctx, batch)
        ctx.errors.raise_pending(glEnd)  # as glEnd reports errors (none are raised inside here)


def _finish(ctx: Context, final: dict[str, Any]) -> None:
    """Leave the state as the blocks' glEnd would: their last attributes current, and color
    material copying the current color."""
    if final:
        ctx.current = ctx.current._replace(**final)
    if ctx.enabled[gl.GL_COLOR_MATERIAL]:
        ctx.apply_color_material()  # the tracked terms take the last color


class RecordedRun:
    """Recorded polygon primitives of a display list (and the current-attribute changes between
    them), drawn as one batch."""

    def __init__(self, items: list[RecordedPrimitive | CurrentChange]) -> None:
        self.items = list(items)
        self.final: dict[str, Any] = {}
        for item in items:
            self.final.update(item.final)
        self.last: tuple[tuple[VertexBatch, ...], list[VertexBatch]] | None = None

    def __repr__(self) -> str:
        count = sum(isinstance(item, RecordedPrimitive) for item in self.items)
        return f"<recorded run: {count} primitives>"

    def batches(self, current: CurrentState) -> list[VertexBatch]:
        """The primitives' vertices as one batch (as several where they cannot be one): each takes,
        for what it does not set itself, the attributes the items before it leave current."""
        parts = []
        for item in self.items:
            if isinstance(item, RecordedPrimitive):
                parts.append(item.batch(current))
            if item.final:
                current = current._replace(**item.final)
        parts_key = tuple(parts)
        if self.last is not None and all(a is b for a, b in zip(parts_key, self.last[0])):
            return self.last[1]  # the same batches: the same merged ones
        merged = merge_batches(parts)
        batches = parts if merged is None else [merged.freeze()]
        self.last = (parts_key, batches)
        return batches

    def execute(self, ctx: Context, args: tuple[Any, ...]) -> None:
        if ctx.begin_mode is not None:  # a primitive is open: each item as its commands would
            for item in self.items:
                command, command_args = item.command
                command.execute(ctx, command_args)
            return
        batches = self.batches(ctx.current)
        _finish(ctx, self.final)
        for batch in batches:
            draw_batch(ctx, batch)
        ctx.errors.raise_pending(glEnd)
