"""Built-in plugin ``log_mcap``: the MCAP sink, registered as ``mcap``.

One ``.mcap`` file per run in the run folder, a channel per stage (JSON messages with JSON-schema
schemas), run metadata (versions, seed, the whole config) and Foxglove-compatible
``foxglove.FrameTransform`` / ``foxglove.SceneUpdate`` messages for hand and object poses. Open
it in Foxglove, or read it back with :func:`dexonomy_plugins.log_mcap.reader.read_mcap`.
The ``mcap`` library is imported only when a sink opens.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from dexonomy_core.hookspecs import hookimpl

if TYPE_CHECKING:
    from dexonomy_core.logging import RunInfo
    from dexonomy_core.registries import SinkRegistry


def make_sink(run: RunInfo) -> Any:
    """Factory registered under ``mcap``: an :class:`~.sink.McapSink` for ``run``."""
    from dexonomy_plugins.log_mcap.sink import McapSink

    return McapSink.from_run(run)


@hookimpl
def dexonomy_register_sinks(registry: SinkRegistry) -> None:
    registry.add("mcap", make_sink)
