"""The integer type of GL enums: an ``int`` that prints its GL name, as PyOpenGL's do."""

from __future__ import annotations


class Constant(int):
    """A GL enum value. Compares and hashes as its integer; ``repr`` gives the GL name."""

    name: str

    def __new__(cls, name: str, value: int) -> Constant:
        self = super().__new__(cls, value)
        self.name = name
        return self

    def __repr__(self) -> str:
        return self.name

    __str__ = __repr__

    def __reduce__(self):  # pickle as (name, value), not as a bare int
        return (Constant, (self.name, int(self)))
