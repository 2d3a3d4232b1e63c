"""The committed web artefacts are up to date: the generated protocol.ts matches the pydantic
models, and the built bundle's stamp matches the sources it was built from."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from gustlab.server import gen_ts

ROOT = Path(__file__).resolve().parents[2]
WEB = ROOT / "web"
STATIC = ROOT / "python" / "gustlab" / "server" / "static"


def test_protocol_ts_is_generated_from_the_python_models(tmp_path):
    out = tmp_path / "protocol.ts"
    gen_ts.main([str(out)])
    committed = (WEB / "src" / "protocol.ts").read_text(encoding="utf-8")
    assert committed == out.read_text(encoding="utf-8"), (
        "web/src/protocol.ts is stale: run `python -m gustlab.server.gen_ts web/src/protocol.ts` "
        "and rebuild the bundle (cd web && npm ci && npm run build)")


def sources_sha256() -> str:
    """Same hash as web/stamp.mjs: sorted paths; path, NUL, bytes, NUL for each."""
    files = sorted([p.relative_to(WEB).as_posix() for p in (WEB / "src").rglob("*") if p.is_file()] +
                   ["index.html", "package-lock.json", "vite.config.ts", "tsconfig.json"])
    h = hashlib.sha256()
    for f in files:
        h.update(f.encode() + b"\0" + (WEB / f).read_bytes() + b"\0")
    return h.hexdigest()


def test_committed_bundle_is_built_from_the_current_sources():
    stamp = json.loads((STATIC / "build-stamp.json").read_text())
    assert stamp["sources_sha256"] == sources_sha256(), (
        "python/gustlab/server/static is stale: cd web && npm ci && npm run build, then commit it")
    html = (STATIC / "index.html").read_text()
    assert "<title>gustlab" in html
    for ref in ("assets/",):
        assert ref in html
