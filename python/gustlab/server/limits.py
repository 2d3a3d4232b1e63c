"""The limits of ``gustlab serve``, defined once (the README's "Server limits" table quotes them).

Every limit answers with an Error message naming it; none ends another session. The replay file
limits (upload size, samples, decoded memory) live with the reader in :mod:`.replay`.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class ServerLimits:
    max_sessions: int = 8
    """Open WebSocket sessions at once; the next one gets an Error and is closed (code 1013)."""
    engine_timeout_s: float = 10.0
    """Longest an engine call (Apply, reset, step, replaying a recording, reading a replay file)
    may take; past it the caller gets an Error and the call is abandoned (see ``max_stuck_calls``)."""
    max_stuck_calls: int = 4
    """Abandoned engine calls still running; while this many are, new Apply/replay calls get an
    Error instead of another thread."""
    max_message_bytes: int = 64 * 1024
    """Largest client message handled; a bigger one gets an Error and the session stays."""
    max_frame_bytes: int = 16 * 1024 * 1024
    """Largest WebSocket frame the transport reads; past it the connection closes (code 1009)."""
    messages_per_s: int = 200
    """Sustained client messages per second per session (token bucket as deep); past it messages are
    dropped with one Error a second."""
    heavy_per_s: float = 4.0
    """Apply, reset, step and replay_recording per second per session (bucket as deep; the page sends
    them on a click)."""
    control_per_s: float = 60.0
    """Set-point, gains, modes and controller changes per second per session (each rebuilds the
    vehicle model; bucket as deep). The page sends set-points at 20 Hz while a key is held."""
    concurrent_uploads: int = 2
    """Replay files parsed at once over all sessions (others wait their turn)."""


DEFAULT_LIMITS = ServerLimits()
