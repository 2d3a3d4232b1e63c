"""Shared pieces of the browser tests: Chromium (Playwright, /usr/bin/chromium), a page on a
running server, and small readers of the page's state and pixels."""

from __future__ import annotations

import math
import time
from collections.abc import Iterator
from contextlib import contextmanager

from playwright.sync_api import Browser, Page

CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--enable-unsafe-swiftshader"]
READY = "window.gustlab && gustlab.hello && gustlab.states > 10"


@contextmanager
def open_page(browser: Browser, base: str, width: int = 1280, height: int = 720, init_script: str | None = None,
              ready: str = READY) -> Iterator[Page]:
    ctx = browser.new_context(viewport={"width": width, "height": height}, accept_downloads=True)
    if init_script:
        ctx.add_init_script(init_script)
    pg = ctx.new_page()
    errors: list[str] = []
    pg.on("pageerror", lambda e: errors.append(str(e)))
    pg.goto(base)
    pg.wait_for_function(ready, timeout=30_000)
    try:
        yield pg
        restore_holds(pg)
    finally:
        ctx.close()
    assert not errors, errors


RESTORE = """() => { const c = gustlab.conn;
  c.send({ type: "controller", controller: "thesis-pid" });
  c.send({ type: "modes", keep_attitude: true, keep_altitude: true, keep_position: true });
  c.send({ type: "setpoint", position_m: [0, 0, 15], yaw_deg: 0 }); }"""


def restore_holds(page: Page) -> None:
    """A session's holds, controller and set-point carry over to the next page (a reload keeps
    them): put the preset's back so every test starts from the same vehicle."""
    if not page.evaluate("gustlab.conn.open"):
        return
    page.evaluate(RESTORE)
    page.wait_for_function("""(() => { const c = gustlab.control; return c.controller === "thesis-pid" && c.keep_attitude
        && c.keep_altitude && c.keep_position && c.setpoint_position_m[2] === 15 && c.setpoint_position_m[0] === 0; })()""",
                           timeout=20_000)


def euler_deg(q) -> tuple[float, float, float]:
    w, x, y, z = q
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return math.degrees(roll), math.degrees(pitch), math.degrees(yaw)


def wait_hover(page: Page, z_min: float = 13.0, vz_max: float = 1.0, timeout_ms: int = 60_000) -> None:
    """Until the default vehicle has climbed to its 15 m set-point and settled."""
    page.wait_for_function(f"gustlab.state.p_W[2] > {z_min} && Math.abs(gustlab.state.v_W[2]) < {vz_max}",
                           timeout=timeout_ms)


def sample_states(page: Page, seconds: float, every_s: float = 0.1) -> list[dict]:
    """The page's current State, read every ``every_s`` for ``seconds``."""
    out, t_end = [], time.monotonic() + seconds
    while time.monotonic() < t_end:
        out.append(page.evaluate("gustlab.state"))
        time.sleep(every_s)
    return out


def focus_view(page: Page) -> None:
    """Keys go to the page, not a form field: a click on the 3D view (no actionability wait:
    with software WebGL frames are slow) and no focused input."""
    page.mouse.click(300, 300)
    page.evaluate("document.activeElement && document.activeElement.blur()")


PIXELS = """([r, g, b, tol, x0, y0, x1, y1]) => {
  const v = gustlab.view; v.render();  // read the frame in the same task that drew it
  const src = v.renderer.domElement, c = document.createElement("canvas");
  c.width = src.width; c.height = src.height;
  const ctx = c.getContext("2d"); ctx.drawImage(src, 0, 0);
  const X0 = Math.floor(x0 * c.width), Y0 = Math.floor(y0 * c.height), X1 = Math.ceil(x1 * c.width), Y1 = Math.ceil(y1 * c.height);
  const d = ctx.getImageData(X0, Y0, X1 - X0, Y1 - Y0).data;
  let hit = 0, n = 0, sum = [0, 0, 0];
  for (let i = 0; i < d.length; i += 4) {
    n++; sum[0] += d[i]; sum[1] += d[i + 1]; sum[2] += d[i + 2];
    if (Math.abs(d[i] - r) <= tol && Math.abs(d[i + 1] - g) <= tol && Math.abs(d[i + 2] - b) <= tol) hit++;
  }
  return { fraction: hit / n, mean: sum.map((s) => s / n) };
}"""


def pixels(page: Page, rgb=(0, 0, 0), tol: int = 0, box=(0.0, 0.0, 1.0, 1.0)) -> dict:
    """Fraction of the rendered frame's pixels within ``tol`` of ``rgb`` in ``box`` (fractions of
    the canvas: x0, y0, x1, y1), and the box's mean colour."""
    return page.evaluate(PIXELS, [*rgb, tol, *box])
