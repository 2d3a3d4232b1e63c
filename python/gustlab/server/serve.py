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
            print(f"gustlab serve: restored the last settings from {settings_file} (--fresh ignores them)")
        except ConfigError as err:
            print(f"gustlab serve: ignoring {settings_file}:\n{err}", file=sys.stderr)
            sc = load_preset("thesis-quad")
    return sc.with_overrides(args.overrides) if args.overrides else sc


def serve(args: argparse.Namespace) -> int:
    import uvicorn

    from ..sim import Simulator
    from .app import create_app

    settings_file = Path(args.settings_file) if args.settings_file else default_settings_file()
    sc = starting_scenario(args, settings_file)
    Simulator(sc, n=1)  # fail now (exit 2) rather than in the first session
    study = None
    if getattr(args, "study", None):
        from .study_runs import StudyRuns

        study = StudyRuns(args.study)  # a bad folder is a GustlabError (exit 2) naming the file
    app = create_app(sc, persist_path=settings_file, host=args.host, study=study)
    config = uvicorn.Config(app, host=args.host, port=args.port, log_level="warning", ws="websockets-sansio", ws_max_size=1 << 20,
                            ws_ping_interval=20.0)
    server = uvicorn.Server(config)

    def announce() -> None:
        import time

        while not server.started:
            time.sleep(0.05)
        port = server.servers[0].sockets[0].getsockname()[1] if server.servers else args.port
        host = "127.0.0.1" if args.host in ("0.0.0.0", "::") else args.host
        url = f"http://{host}:{port}/"
        print(f"gustlab serve: {sc.meta.name} at {url} (Ctrl-C stops)", flush=True)
        if not args.no_browser:
            webbrowser.open(url)

    threading.Thread(target=announce, daemon=True).start()
    server.run()
    return 0
