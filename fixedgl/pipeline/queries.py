"""Occlusion query objects (GL 1.5, GL 2.1 section 4.1.7): names, results, the active query.

While a GL_SAMPLES_PASSED query is active the rasterizer adds the fragments that pass the depth
test to it (:meth:`QueryObjects.count_samples`). Rendering is synchronous, so a result is
available as soon as the query ends.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from fixedgl.pipeline.buffers import unused_names

QUERY_COUNTER_BITS = 64  # Mesa 22.3 (llvmpipe)


@dataclass
class QueryObject:
    name: int
    result: int = 0


@dataclass
class QueryObjects:
    """The query namespace: names glGenQueries reserved, objects used by glBeginQuery since
    (glIsQuery is true once a query has been begun, as in Mesa), and the active query."""

    objects: dict[int, QueryObject] = field(default_factory=dict)
    reserved: set[int] = field(default_factory=set)
    active: QueryObject | None = None

    def generate(self, count: int) -> list[int]:
        names = unused_names(self.objects.keys() | self.reserved, count)
        self.reserved.update(names)
        return names

    def count_samples(self, samples: int) -> None:
        """Fragments that passed the depth test (called by the rasterizer for every batch)."""
        if self.active is not None:
            self.active.result += samples
