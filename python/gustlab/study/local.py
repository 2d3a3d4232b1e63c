"""Local executor: the chunks one after another, each on all cores of the engine (threads)."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from .chunks import Chunk, run_chunk


def run_local(tasks: list[tuple[Chunk, dict[str, Any]]]) -> Iterator[tuple[Chunk, Any, float]]:
    """Yield (chunk, table, simulation wall time) as each chunk completes."""
    for chunk, task in tasks:
        table, wall = run_chunk(task)
        yield chunk, table, wall
