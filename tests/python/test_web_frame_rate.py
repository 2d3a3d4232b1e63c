"""With software WebGL the page trades resolution for frame rate (issue 16's ≥ 30 fps): while
frames are slow the view is drawn at fewer pixels, down to half the screen's resolution, and the
canvas still fills the window."""

from __future__ import annotations

from web_util import open_page

# Frames made slow on purpose: 45 ms of work in every animation frame (at most 22 fps).
SLOW_FRAMES = """() => { window.__burn = true;
  const burn = () => { const t = performance.now(); while (performance.now() - t < 45); if (window.__burn) requestAnimationFrame(burn); };
  requestAnimationFrame(burn); }"""


def test_slow_software_frames_lower_the_resolution_not_the_view(browser, base):
    with open_page(browser, base, 1280, 720) as page:
        assert page.evaluate("gustlab.view.software")  # headless Chromium: SwiftShader
        page.evaluate(SLOW_FRAMES)
        page.wait_for_function("gustlab.view.renderer.domElement.width === 640", timeout=20_000)  # 1280 × 0.5
        canvas = page.evaluate("(() => { const c = gustlab.view.renderer.domElement; return [c.height, c.style.width, c.style.height]; })()")
        assert canvas == [360, "1280px", "720px"]  # fewer pixels, stretched over the whole window
        assert page.evaluate("gustlab.view.pixelRatio") == 0.5
        page.evaluate("window.__burn = false")
