"""Placeholder: filled in by the rasterizer work (see issue 5)."""

__all__: list[str] = []
