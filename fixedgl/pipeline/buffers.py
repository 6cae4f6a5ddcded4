"""Buffer objects (GL 1.5, GL 2.1 section 2.9): named stores of bytes, and what is bound where.

A buffer's bytes are one numpy array that stays where it is while the buffer keeps its size: a
mapped buffer hands out that array's address, so writes through the pointer land in the buffer,
and arrays sourced from the buffer read it at draw time. glBufferData replaces the array.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from fixedgl import constants as gl

BUFFER_TARGETS = (gl.GL_ARRAY_BUFFER, gl.GL_ELEMENT_ARRAY_BUFFER, gl.GL_PIXEL_PACK_BUFFER,
                  gl.GL_PIXEL_UNPACK_BUFFER)
# The glGet pname of each target's binding.
TARGET_BINDINGS = {
    gl.GL_ARRAY_BUFFER: gl.GL_ARRAY_BUFFER_BINDING,
    gl.GL_ELEMENT_ARRAY_BUFFER: gl.GL_ELEMENT_ARRAY_BUFFER_BINDING,
    gl.GL_PIXEL_PACK_BUFFER: gl.GL_PIXEL_PACK_BUFFER_BINDING,
    gl.GL_PIXEL_UNPACK_BUFFER: gl.GL_PIXEL_UNPACK_BUFFER_BINDING,
}
USAGES = (gl.GL_STREAM_DRAW, gl.GL_STREAM_READ, gl.GL_STREAM_COPY, gl.GL_STATIC_DRAW, gl.GL_STATIC_READ,
          gl.GL_STATIC_COPY, gl.GL_DYNAMIC_DRAW, gl.GL_DYNAMIC_READ, gl.GL_DYNAMIC_COPY)
ACCESSES = (gl.GL_READ_ONLY, gl.GL_WRITE_ONLY, gl.GL_READ_WRITE)


class BufferObject:
    """One buffer object (GL 2.1 table 2.6 for its parameters' initial values).

    Mutable on purpose: binding points hold the object itself, and its bytes are shared with
    whoever maps it, so a change is seen everywhere it is bound, as GL specifies.
    """

    def __init__(self, name: int) -> None:
        self.name = name
        self.data = np.zeros(0, dtype=np.uint8)
        self.usage: int = gl.GL_STATIC_DRAW
        self.mapped_access: int | None = None  # the glMapBuffer access while mapped

    @property
    def mapped(self) -> bool:
        return self.mapped_access is not None

    @property
    def access(self) -> int:
        """GL_BUFFER_ACCESS: the mapping's access; GL_READ_WRITE while unmapped (as Mesa reports)."""
        return gl.GL_READ_WRITE if self.mapped_access is None else self.mapped_access

    @property
    def size(self) -> int:
        return len(self.data)

    @property
    def address(self) -> int:
        """Where the bytes are (what glMapBuffer returns)."""
        return int(self.data.__array_interface__["data"][0])

    def __repr__(self) -> str:
        return f"<buffer {self.name}: {self.size} bytes{' mapped' * self.mapped}>"


@dataclass(frozen=True)
class BufferBindings:
    """The buffer bound to each target (None: 0). GL_ARRAY_BUFFER and GL_ELEMENT_ARRAY_BUFFER are
    GL_CLIENT_VERTEX_ARRAY_BIT state, the pixel ones GL_CLIENT_PIXEL_STORE_BIT state."""

    array: BufferObject | None = None
    element_array: BufferObject | None = None
    pixel_pack: BufferObject | None = None
    pixel_unpack: BufferObject | None = None

    FIELDS = {gl.GL_ARRAY_BUFFER: "array", gl.GL_ELEMENT_ARRAY_BUFFER: "element_array",
              gl.GL_PIXEL_PACK_BUFFER: "pixel_pack", gl.GL_PIXEL_UNPACK_BUFFER: "pixel_unpack"}

    def bound(self, target: int) -> BufferObject | None:
        return getattr(self, self.FIELDS[target])

    def name(self, target: int) -> int:
        buffer = self.bound(target)
        return 0 if buffer is None else buffer.name

    def with_binding(self, target: int, buffer: BufferObject | None) -> BufferBindings:
        return replace(self, **{self.FIELDS[target]: buffer})

    def without(self, buffer: BufferObject) -> BufferBindings:
        """These bindings with ``buffer`` unbound wherever it is bound (it is being deleted)."""
        return replace(self, **{f: None for f in self.FIELDS.values() if getattr(self, f) is buffer})


def unused_names(taken: set[int], count: int) -> list[int]:
    """The ``count`` smallest positive names not in ``taken`` (glGenBuffers, glGenQueries)."""
    names, candidate = [], 1
    while len(names) < count:
        if candidate not in taken:
            names.append(candidate)
        candidate += 1
    return names


@dataclass
class BufferObjects:
    """The buffer-object namespace: names glGenBuffers reserved, and the objects bound since
    (a name becomes an object, and glIsBuffer true, when it is first bound, as in Mesa)."""

    objects: dict[int, BufferObject] = field(default_factory=dict)
    reserved: set[int] = field(default_factory=set)

    def generate(self, count: int) -> list[int]:
        names = unused_names(self.objects.keys() | self.reserved, count)
        self.reserved.update(names)
        return names

    def get_or_create(self, name: int) -> BufferObject:
        buffer = self.objects.get(name)
        if buffer is None:
            buffer = self.objects[name] = BufferObject(name)
            self.reserved.discard(name)
        return buffer

    def delete(self, name: int) -> BufferObject | None:
        """Forget ``name``; the object it named, if any (the caller unbinds it)."""
        self.reserved.discard(name)
        return self.objects.pop(name, None)
