"""The page under hostile data (issue 12, "Server" items 3 and 4), in Chromium against a real
server: a replay file name is shown as text, never run as markup; the page works under its
Content-Security-Policy; a State with null, NaN or huge numbers neither throws nor stops drawing."""

from __future__ import annotations

import time

import pytest
from playwright.sync_api import expect


@pytest.fixture
def page(base, browser):
    ctx = browser.new_context(viewport={"width": 1280, "height": 800})  # the server's CSP in force
    pg = ctx.new_page()
    errors: list[str] = []
    violations: list[str] = []
    pg.on("pageerror", lambda e: errors.append(str(e)))
    pg.on("console", lambda m: violations.append(m.text) if "Content Security Policy" in m.text else None)
    pg.goto(base)
    pg.wait_for_function("() => window.gustlab && gustlab.hello && gustlab.states > 10", timeout=20_000)
    yield pg
    ctx.close()
    assert not errors, errors
    assert not violations, violations


XSS_NAME = '<img src=x onerror="window.__xss=1">.csv'


def test_item3_a_replay_file_name_is_shown_as_text_not_markup(page, tmp_path):
    f = tmp_path / XSS_NAME
    f.write_text("t_s,x_m,y_m,z_m,qw,qx,qy,qz\n0,0,0,1,1,0,0,0\n0.1,0,0,1.1,1,0,0,0\n")
    page.locator("#panel-stats summary").click()
    page.locator("#replay-file").set_input_files(f)
    page.locator("#replay-load").click()
    page.wait_for_function("() => gustlab.replay && gustlab.replay.active && gustlab.state.replay", timeout=10_000)
    expect(page.locator("#hud")).to_contain_text(XSS_NAME)
    time.sleep(0.5)
    assert page.evaluate("window.__xss") is None
    assert page.locator("#hud img").count() == 0
    page.locator("#replay-stop").click()


POISON = """(kind) => {
  // Every State the page receives from now on carries bad numbers of the given kind.
  const ws = gustlab.conn.ws, real = ws.onmessage;
  const bad = kind === "null" ? null : kind === "nan" ? NaN : 1e308;
  window.__poisoned = 0;
  ws.onmessage = (ev) => {
    const m = JSON.parse(ev.data);
    if (m.type === "state") {
      window.__poisoned++;
      m.p_W = [bad, bad, bad]; m.v_W = [bad, 0, bad]; m.q_WB_wxyz = [bad, 0, 0, 0]; m.t_s = kind === "huge" ? m.t_s : bad;
      m.delta_pos_m = bad; m.delta_alt_m = bad; m.delta_att_rad_s = bad; m.wind_v_W = [bad, bad, bad];
      m.rotor_thrust_n = m.rotor_thrust_n.map(() => bad); m.rotor_speed_rad_s = m.rotor_speed_rad_s.map(() => bad);
    }
    gustlab.conn.emit(m); // as parsed, so NaN stays NaN (JSON would carry it as null)
  };
  window.__unpoison = () => { ws.onmessage = real; };
}"""


@pytest.mark.parametrize("kind", ["null", "nan", "huge"])
def test_item4_the_page_survives_states_with_bad_numbers(page, kind):
    page.evaluate(POISON, kind)
    page.wait_for_function("() => window.__poisoned > 30", timeout=10_000)
    frames = page.evaluate("new Promise(r => { let n = 0; const f = () => (++n < 20 ? requestAnimationFrame(f) : r(n)); requestAnimationFrame(f); })")
    time.sleep(0.3)  # the HUD redraws at 10 Hz
    hud = page.locator("#hud").inner_text()
    page.evaluate("window.__unpoison()")
    assert frames == 20  # the render loop keeps running
    assert "altitude" in hud and ("–" in hud or "e+308" in hud)
    n = page.evaluate("gustlab.states")
    page.wait_for_function(f"() => gustlab.states > {n} + 10 && Number.isFinite(gustlab.state.p_W[2])", timeout=5_000)
