"""The interactive simulator's web server (``gustlab serve``): HTTP for the built page,
one WebSocket per session. See protocol.py for the messages, session.py for the real-time loop."""

from .app import create_app

__all__ = ["create_app"]
