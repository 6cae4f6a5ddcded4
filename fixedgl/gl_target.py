"""Which GL module a client library (GLU, GLUT) calls: ``fixedgl.GL`` unless a test or tool
replaces it with a stand-in (e.g. a recorder) for the duration of a ``with`` block."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any, TypeVar

T = TypeVar("T")


class GLTarget:
    """Call it to get the GL module; ``drawing_to(module)`` replaces it inside a block.
    Looked up at each call, so the replacement reaches code that is already running."""

    def __init__(self, client: str) -> None:
        self.client = client
        self._override: Any = None

    def __call__(self) -> Any:
        if self._override is not None:
            return self._override
        import fixedgl.GL

        return fixedgl.GL

    @contextmanager
    def drawing_to(self, module: T) -> Iterator[T]:
        """Make the client call ``module`` (anything with the GL functions it uses) in the block."""
        previous, self._override = self._override, module
        try:
            yield module
        finally:
            self._override = previous
