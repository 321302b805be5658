"""What the annotation app's modes share: a status line in the page, and actions whose failure
becomes a message there instead of an error that kills the server."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from dexonomy_core.errors import DexonomyError


class Panel:
    """A mode of the app: subclasses set ``state`` (with ``message`` and ``errors``),
    ``status`` (a markdown element) and ``folder`` (its controls), and say what showing and
    hiding the mode does to the scene (``visible``'s setter)."""

    state: Any
    status: Any
    folder: Any

    @property
    def visible(self) -> bool:
        return bool(self.folder.visible)

    def _say(self, text: str) -> None:
        self.state.message = text
        self.status.content = text

    def _guarded(self, fn: Callable[[], Any]) -> None:
        """Run an action; a failure is a message in the page, not a dead server."""
        try:
            fn()
        except DexonomyError as exc:
            self.state.errors += 1
            self._say(f"**Error:** {exc}")
        except Exception as exc:  # the server must survive any bad input
            self.state.errors += 1
            self._say(f"**Error:** {type(exc).__name__}: {exc}")
