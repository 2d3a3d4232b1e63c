"""Interactive-simulator figures (measured, not asserted): state-stream rate and real-time factor
over a real uvicorn on loopback, server-side input latency (a `manual` message → the first
streamed state that carries its `seq`), and the page's frame rate in headless Chromium.

    python benchmarks/web_speed.py          # writes benchmarks/results/web.md
"""

from __future__ import annotations

import asyncio
import datetime as dt
import json
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "python"))

from server_util import running_server  # noqa: E402
from websockets.asyncio.client import connect  # noqa: E402


async def _next(ws, kind):
    while True:
        msg = json.loads(await ws.recv())
        if msg["type"] == kind:
            return msg


async def stream_and_latency(base: str, seconds: float = 5.0, probes: int = 20):
    url = base.replace("http", "ws") + "/ws"
    async with connect(url, origin=base) as ws:
        await _next(ws, "hello")
        first = await _next(ws, "state")
        t0, n = time.monotonic(), 0
        while time.monotonic() - t0 < seconds:
            last = await _next(ws, "state")
            n += 1
        wall = time.monotonic() - t0
        rate, rtf = n / wall, (last["t_s"] - first["t_s"]) / wall
        lat = []
        for seq in range(1, probes + 1):
            await ws.send(json.dumps({"type": "manual", "thrust": 0.5, "seq": seq}))
            sent = time.monotonic()
            while (await _next(ws, "state"))["input_seq"] != seq:
                pass
            lat.append(time.monotonic() - sent)
        return rate, rtf, lat


def page_fps(base: str, seconds: float = 5.0) -> tuple[float, list[float]]:
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path="/usr/bin/chromium", args=[
            "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
            "--enable-unsafe-swiftshader"])
        page = browser.new_page(viewport={"width": 1280, "height": 800})
        page.goto(base)
        page.wait_for_timeout(2000)
        frames = page.evaluate("""(ms) => new Promise(res => { let n = 0; const t0 = performance.now();
            const f = () => { n++; if (performance.now() - t0 < ms) requestAnimationFrame(f); else res(n); };
            requestAnimationFrame(f); })""", seconds * 1000)
        # The page sends its stick state (with a sequence number) at least every 250 ms and
        # records, per message, the time until the first streamed state that carries it.
        latencies = page.evaluate("() => window.gustlab.latencyMs.slice()")
        browser.close()
        return frames / seconds, latencies


def main() -> None:
    with running_server() as base:
        rate, rtf, lat = asyncio.run(stream_and_latency(base))
        fps, page_lat = page_fps(base)
    lines = [
        "# Interactive simulator figures (`python benchmarks/web_speed.py`)", "",
        f"- date: {dt.datetime.now(dt.timezone.utc).isoformat(timespec='seconds')}; machine: 2 cores; loopback; "
        "Debian Chromium headless with software WebGL (SwiftShader)",
        f"- state stream: {rate:.1f} Hz over 5 s; real-time factor {rtf:.3f}",
        f"- input latency (manual message → first state carrying it), server side: median "
        f"{statistics.median(lat) * 1000:.1f} ms, max {max(lat) * 1000:.1f} ms over {len(lat)} probes",
        f"- page frame rate (requestAnimationFrame over 5 s): {fps:.1f} fps",
        f"- input latency in the page (stick message sent → first state carrying it received): median "
        f"{statistics.median(page_lat):.1f} ms, max {max(page_lat):.1f} ms over {len(page_lat)} messages", "",
    ]
    out = ROOT / "benchmarks" / "results" / "web.md"
    out.write_text("\n".join(lines), encoding="utf-8")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
