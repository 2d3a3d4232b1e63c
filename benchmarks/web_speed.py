"""Interactive-simulator figures (measured, not asserted): state-stream rate and real-time factor
over a real uvicorn on loopback, server-side input latency (a `manual` message → the first
streamed state that carries its `seq`), and in headless Chromium at 1280×720 with the wind
streaks on, for the single-vehicle page and compare mode with 4 designs: frame rate, State
messages received per second, real-time factor, stick → state latency (the page's own figure for
its stick messages) and key → state latency (from a key event, measured outside the page).

    python benchmarks/web_speed.py          # writes benchmarks/results/web.md
"""

from __future__ import annotations

import asyncio
import datetime as dt
import json
import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "python"))

from websockets.asyncio.client import connect  # noqa: E402

from server_util import running_server  # noqa: E402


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


FPS_JS = """(ms) => new Promise(res => { let n = 0; const t0 = performance.now();
    const s0 = gustlab.states, t_s0 = gustlab.state.t_s, l0 = gustlab.latencyMs.length;
    const f = () => { n++; if (performance.now() - t0 < ms) requestAnimationFrame(f);
      else res({ frames: n, wall_s: (performance.now() - t0) / 1000, states: gustlab.states - s0,
                 sim_s: gustlab.state.t_s - t_s0, latency: gustlab.latencyMs.slice(l0),
                 streaks: gustlab.view.windField.lines.visible, vehicles: gustlab.view.drawings.length,
                 software: gustlab.view.software, pixel_ratio: gustlab.view.pixelRatio }); };
    requestAnimationFrame(f); })"""
COMPARE_4 = ("gustlab.conn.send({type: 'compare', designs: [{name: 'quad', rotors: 4}, {name: 'hexa', rotors: 6}, "
             "{name: 'octo', rotors: 8}, {name: 'quad pid', rotors: 4, controller: 'pid'}]})")


# Key → state, measured outside the page's code (so any build of the page measures alike): every
# message the page sends and every State's arrival, with times (performance.now(), ms).
KEY_LOG = """window.__sent = []; window.__keys = [];
const send = WebSocket.prototype.send;
WebSocket.prototype.send = function (data) { window.__sent.push([performance.now(), JSON.parse(data)]); return send.call(this, data); };
for (const kind of ["keydown", "keyup"]) window.addEventListener(kind, (e) => {
  if (e.key === "q" && !e.repeat) window.__keys.push([e.timeStamp, kind === "keydown" ? 1 : 0]); }, true);"""
WATCH_STATES = """() => { window.__arrived = []; gustlab.conn.on((m) => {
  if (m.type === "state") window.__arrived.push([performance.now(), m.input_seq]); }); }"""
# For each Q key event: the first stick message after it that carries its yaw stick, then the
# first State that carries that message: event time → that State's arrival.
KEY_LATENCY = """() => window.__keys.map(([t, yaw]) => {
  const m = window.__sent.find(([ts, msg]) => ts >= t && msg.type === "manual" && msg.yaw_rate === yaw);
  const a = m && window.__arrived.find(([ta, seq]) => ta >= m[0] && seq >= m[1].seq);
  return a ? a[0] - t : null; }).filter((x) => x !== null)"""


def key_latency(page, presses: int = 10) -> list[float]:
    """Q pressed and released through Playwright (the browser's input path): ms from each key
    event to the arrival of the first State that carries its stick."""
    page.mouse.click(300, 300)  # the 3D view has the keys
    page.evaluate(WATCH_STATES)
    for _ in range(presses):
        page.keyboard.down("q")
        page.wait_for_timeout(150)
        page.keyboard.up("q")
        page.wait_for_timeout(250)
    page.wait_for_timeout(500)
    return page.evaluate(KEY_LATENCY)


def page_figures(base: str, seconds: float = 8.0) -> dict[str, dict]:
    """Page frame rate, State messages received per second, real-time factor and stick → state
    latency in headless Chromium at 1280×720, wind streaks on: one vehicle, then compare mode
    with 4 designs."""
    from playwright.sync_api import sync_playwright

    out = {}
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path="/usr/bin/chromium", args=[
            "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
            "--enable-unsafe-swiftshader"])
        for name, setup in (("single vehicle", None), ("compare, 4 vehicles", COMPARE_4)):
            page = browser.new_page(viewport={"width": 1280, "height": 720})
            page.add_init_script(KEY_LOG)
            page.goto(base)
            page.wait_for_function("() => window.gustlab && gustlab.states > 10", timeout=60_000)
            if setup:
                page.evaluate(setup)
                page.wait_for_function("() => gustlab.compare && gustlab.compareStates.length === 4", timeout=30_000)
            page.wait_for_timeout(3000)
            # The page sends its stick state (with a sequence number) at least every 250 ms and
            # records, per message, the time until the first streamed state that carries it.
            out[name] = page.evaluate(FPS_JS, seconds * 1000)
            out[name]["key_latency"] = key_latency(page)
            page.close()
        browser.close()
    return out


def main() -> None:
    with running_server() as base:
        rate, rtf, lat = asyncio.run(stream_and_latency(base))
        pages = page_figures(base)
    load = os.getloadavg()
    lines = [
        "# Interactive simulator figures (`python benchmarks/web_speed.py`)", "",
        f"- date: {dt.datetime.now(dt.UTC).isoformat(timespec='seconds')}; machine: {os.cpu_count()} cores, "
        f"load average {load[0]:.1f} / {load[1]:.1f} / {load[2]:.1f} (1 / 5 / 15 min) while measuring — "
        "the machine was shared, so these are lower bounds of what it does unloaded; loopback; "
        "Debian Chromium headless with software WebGL (SwiftShader), 1280×720, wind streaks on",
        "", "Server (WebSocket client, no page):", "",
        f"- state stream: {rate:.1f} Hz over 5 s; real-time factor {rtf:.3f}",
        f"- input latency (manual message → first state carrying it): median "
        f"{statistics.median(lat) * 1000:.1f} ms, max {max(lat) * 1000:.1f} ms over {len(lat)} probes",
        "", "Page (target: ≥ 30 fps, 60 Hz state stream at real time, stick → state median ≤ 50 ms):", "",
        "| page | frames/s | states/s received | real-time factor | stick → state median (max), ms | "
        "messages | streaks | software GL (resolution drawn at the end) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for name, f in pages.items():
        lat_ms = f["latency"]
        med = f"{statistics.median(lat_ms):.0f} ({max(lat_ms):.0f})" if lat_ms else "–"
        lines.append(f"| {name} ({f['vehicles']} drawn) | {f['frames'] / f['wall_s']:.1f} | {f['states'] / f['wall_s']:.1f} | "
                     f"{f['sim_s'] / f['wall_s']:.3f} | {med} | {len(lat_ms)} | {'on' if f['streaks'] else 'off'} | "
                     f"{'yes' if f['software'] else 'no'} ({f['pixel_ratio'] * 100:.1f} %) |")
    lines += ["", "Key → state (Q pressed for 150 ms and released, 10 times, through Playwright; from each key event to "
              "the arrival of the first State carrying its stick; measured outside the page's code):", ""]
    for name, f in pages.items():
        k = f["key_latency"]
        lines.append(f"- {name}: median {statistics.median(k):.0f} ms, max {max(k):.0f} ms over {len(k)} key events"
                     if k else f"- {name}: –")
    lines.append("")
    out = ROOT / "benchmarks" / "results" / "web.md"
    out.write_text("\n".join(lines), encoding="utf-8")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
