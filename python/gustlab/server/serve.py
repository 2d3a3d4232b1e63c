"""``gustlab serve``: resolve the starting scenario, bind uvicorn, open the browser."""

from __future__ import annotations

import argparse
import os
import sys
import threading
import webbrowser
from pathlib import Path

from ..config import load_preset, load_scenario
from ..errors import ConfigError
from ..sim import Simulator


def default_settings_file() -> Path:
    base = os.environ.get("XDG_CONFIG_HOME") or os.path.join(os.path.expanduser("~"), ".config")
    return Path(base) / "gustlab" / "serve-last.toml"


def starting_scenario(args: argparse.Namespace, settings_file: Path):
    if args.config:
        sc = load_scenario(args.config)
    elif args.preset or args.fresh or not settings_file.exists():
        sc = load_preset(args.preset or "thesis-quad")
    else:
        try:
            sc = load_scenario(settings_file)
            Simulator(sc, n=1)  # settings the engine refuses (e.g. saved by an older gustlab) are ignored
            print(f"gustlab serve: restored the last settings from {settings_file} (--fresh ignores them)")
        except ConfigError as err:
            print(f"gustlab serve: ignoring {settings_file}:\n{err}", file=sys.stderr)
            sc = load_preset("thesis-quad")
    return sc.with_overrides(args.overrides) if args.overrides else sc


def serve(args: argparse.Namespace) -> int:
    import uvicorn

    from .app import create_app
    from .limits import DEFAULT_LIMITS
    from .security import bound_hosts, is_loopback, new_token

    settings_file = Path(args.settings_file) if args.settings_file else default_settings_file()
    sc = starting_scenario(args, settings_file)
    Simulator(sc, n=1)  # fail now (exit 2) rather than in the first session
    token = None if is_loopback(args.host) else new_token()
    study = None
    if getattr(args, "study", None):
        from .study_runs import StudyRuns

        study = StudyRuns(args.study)  # a bad folder is a GustlabError (exit 2) naming the file
    app = create_app(sc, persist_path=settings_file, host=args.host, token=token, study=study)
    config = uvicorn.Config(app, host=args.host, port=args.port, log_level="warning", ws="websockets-sansio",
                            ws_max_size=DEFAULT_LIMITS.max_frame_bytes, ws_ping_interval=20.0,
                            timeout_graceful_shutdown=2)
    server = uvicorn.Server(config)

    def announce() -> None:
        import time

        while not server.started:
            time.sleep(0.05)
        port = server.servers[0].sockets[0].getsockname()[1] if server.servers else args.port
        if token is None:
            url = f"http://{'[::1]' if args.host == '::1' else args.host}:{port}/"
            print(f"gustlab serve: {sc.meta.name} at {url} (Ctrl-C stops)", flush=True)
        else:
            hosts = sorted((h for h in bound_hosts(args.host) if not is_loopback(h) and h not in ("0.0.0.0", "::")),
                           key=lambda h: (":" in h, h))  # IPv4 first
            urls = [f"http://{f'[{h}]' if ':' in h else h}:{port}/?token={token}" for h in hosts]
            url = urls[0] if urls else f"http://127.0.0.1:{port}/?token={token}"
            print(f"gustlab serve: WARNING: bound to {args.host}, so anyone who can reach this machine and has the "
                  "token below can fly, change settings and upload files; bind 127.0.0.1 unless you need that",
                  file=sys.stderr, flush=True)
            print(f"gustlab serve: {sc.meta.name} at {url} (Ctrl-C stops)", flush=True)
            for other in urls[1:]:
                print(f"gustlab serve: also at {other}", flush=True)
        if not args.no_browser:
            webbrowser.open(url)

    threading.Thread(target=announce, daemon=True).start()
    server.run()
    return 0
