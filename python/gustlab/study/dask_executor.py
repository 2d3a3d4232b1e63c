"""Dask executor: one task per chunk on a ``distributed`` cluster; parts are written on the client.

The workers need only ``gustlab`` importable (the same version: a task checks it). The chunk
function is pure, so results are bit-identical to a local run with the same seeds.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from ..errors import ConfigError
from .chunks import Chunk, run_chunk


def run_dask(tasks: list[tuple[Chunk, dict[str, Any]]], address: str, key_prefix: str
             ) -> Iterator[tuple[Chunk, Any, float]]:
    """Yield (chunk, table, simulation wall time on the worker) as the cluster completes chunks."""
    try:
        from distributed import Client, as_completed
    except ModuleNotFoundError:  # pragma: no cover - a declared dependency
        raise ConfigError("--scheduler", address, "an installed dask[distributed]", reason="distributed not installed") \
            from None
    try:
        client = Client(address, set_as_default=False)  # connect timeout: distributed.comm.timeouts.connect
    except (OSError, TimeoutError, ValueError) as err:
        raise ConfigError("--scheduler", address, "the address of a running Dask scheduler (tcp://host:port)",
                          reason=f"cannot connect: {err}") from None
    futures: dict[Any, Chunk] = {}
    try:
        for chunk, task in tasks:
            fut = client.submit(run_chunk, task, key=f"{key_prefix}-{chunk.name}", pure=False, retries=1)
            futures[fut] = chunk
        with client.as_current():  # as_completed looks up the current client
            for fut in as_completed(list(futures)):
                table, wall = fut.result()
                yield futures[fut], table, wall
    finally:
        pending = [f for f in futures if not f.done()]
        if pending:
            client.cancel(pending)
        client.close()
