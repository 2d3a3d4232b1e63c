"""What a new pilot hit first (issue 16, "Broken"): each test flies the built page in Chromium
against a real server and failed on the page before the fix."""

from __future__ import annotations

import socket
import time

import pytest
from playwright.sync_api import expect

from server_util import running_server
from web_util import euler_deg, focus_view, open_page, pixels, sample_states, wait_hover


@pytest.fixture
def page(browser, base):
    with open_page(browser, base) as pg:
        yield pg


@pytest.mark.parametrize("controller", ["thesis-pid", "pid"])
def test_holding_a_yaw_key_keeps_the_default_preset_flying(page, controller):
    """Issue: Q for 3 s in the default preset spun the vehicle past 100 °/s, rolled it 68° and
    crashed it (the thesis controller's yaw stick is a raw torque and its loops hold only near
    heading 0)."""
    if controller != "thesis-pid":
        page.locator("#panel-pid summary").click()
        page.locator("#pid-controller").select_option(controller)
        page.wait_for_function(f"gustlab.control.controller === '{controller}'", timeout=15_000)
    wait_hover(page)
    focus_view(page)
    page.keyboard.down("q")
    held = sample_states(page, 3.0)
    page.keyboard.up("q")
    after = sample_states(page, 3.0)
    states = held + after
    assert all(s["status"] == "ok" for s in states), [s["status"] for s in states][-5:]
    rolls = [abs(euler_deg(s["q_WB_wxyz"])[0]) for s in states]
    pitches = [abs(euler_deg(s["q_WB_wxyz"])[1]) for s in states]
    yaw_rates = [abs(s["w_B"][2]) * 57.29578 for s in states]
    assert max(rolls) < 20 and max(pitches) < 20, (max(rolls), max(pitches))
    assert max(yaw_rates) < 100, max(yaw_rates)
    assert max(abs(euler_deg(s["q_WB_wxyz"])[2]) for s in held) > 10  # the key did yaw it
    assert after[-1]["p_W"][2] > 12 and after[-1]["delta_pos_m"] < 3.0


def test_r_and_f_move_the_altitude_setpoint_with_keep_position_off(page):
    page.locator("#keep_position").click()
    page.wait_for_function("gustlab.control.keep_position === false", timeout=15_000)
    z0 = page.evaluate("gustlab.control.setpoint_position_m[2]")
    focus_view(page)
    page.keyboard.down("r")
    time.sleep(1.5)
    page.keyboard.up("r")
    page.wait_for_function(f"gustlab.control.setpoint_position_m[2] > {z0} + 2.0", timeout=15_000)
    z1 = page.evaluate("gustlab.control.setpoint_position_m[2]")
    page.keyboard.down("f")
    time.sleep(1.0)
    page.keyboard.up("f")
    page.wait_for_function(f"gustlab.control.setpoint_position_m[2] < {z1} - 1.0", timeout=15_000)


def test_keys_move_the_setpoint_at_the_intended_speed(page):
    """Issue: the server's echo overwrote the page's set-point with an older one (≈ 60 % speed).
    The hold time is the page's own key events' (a listener of the test's, not the page's code):
    a loaded machine delivers Playwright's key presses late, so wall-clock time between them is not
    the time the key was down in the page."""
    page.evaluate("""window.addEventListener('keydown', e => { if (e.key === 'w' && !e.repeat) window.__w_down = e.timeStamp; });
                     window.addEventListener('keyup', e => { if (e.key === 'w') window.__w_up = e.timeStamp; });""")
    x0 = page.evaluate("gustlab.control.setpoint_position_m[0]")
    focus_view(page)
    page.keyboard.down("w")
    time.sleep(2.0)
    page.keyboard.up("w")
    # the last set-point and its echo: the server's set-point stops moving and equals the page's
    page.wait_for_function(f"gustlab.control.setpoint_position_m[0] > {x0} + 1 && "
                           "Math.abs(gustlab.control.setpoint_position_m[0] - gustlab.setpoint[0]) < 1e-9", timeout=20_000)
    time.sleep(0.5)
    x1 = page.evaluate("gustlab.control.setpoint_position_m[0]")
    held_s = page.evaluate("(window.__w_up - window.__w_down) / 1000")
    assert 1.5 < held_s < 4.0, held_s
    speed = (x1 - x0) / held_s
    assert speed == pytest.approx(3.0, rel=0.05), speed  # SETPOINT_SPEED_MPS
    assert page.evaluate("gustlab.setpoint[0]") == pytest.approx(x1, abs=1e-9)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_a_lost_server_is_shown_and_the_page_reconnects(browser):
    """Issue: killing the server left the HUD on "ok", the banner went after 8 s, no reconnection."""
    port = free_port()
    with running_server(port=port) as url:
        ctx = open_page(browser, url)
        page = ctx.__enter__()
        session = page.evaluate("gustlab.hello.session")
    try:
        expect(page.locator("#link")).to_be_visible(timeout=15_000)
        expect(page.locator("#link")).to_contain_text("lost")
        expect(page.locator("#hud")).to_contain_text("DISCONNECTED", timeout=15_000)
        time.sleep(9.0)  # still shown long after an ordinary error banner would have gone
        expect(page.locator("#link")).to_be_visible()
        with running_server(port=port):
            page.wait_for_function(f"gustlab.hello.session !== '{session}' && gustlab.conn.link === 'open'",
                                   timeout=20_000)
            n = page.evaluate("gustlab.states")
            page.wait_for_function(f"gustlab.states > {n} + 10", timeout=20_000)
            expect(page.locator("#link")).to_be_hidden()
            expect(page.locator("#hud")).not_to_contain_text("DISCONNECTED")
    finally:
        ctx.__exit__(None, None, None)


BAR_RGB = (0x94, 0x67, 0xbd)  # the thrust bars' colour (vehicle3d.ts)


def test_the_onboard_camera_is_not_blocked_by_the_vehicle(page):
    """Issue: the front rotor's thrust bar stood in the middle of the on-board view."""
    wait_hover(page)
    page.locator("#camera").select_option("pursuit")
    # the pursuit camera eases in behind the vehicle: wait (slow software frames) until the
    # detector sees the bars from behind, then compare the on-board view with that figure
    seen = 0.0
    for _ in range(40):
        seen = pixels(page, BAR_RGB, tol=18)["fraction"]
        if seen > 0.0001:
            break
        time.sleep(0.25)
    assert seen > 0.0001
    page.locator("#camera").select_option("onboard")
    time.sleep(0.3)
    onboard = pixels(page, BAR_RGB, tol=18)["fraction"]
    assert onboard < 0.1 * seen, (onboard, seen)


def test_turning_keep_altitude_off_starts_from_hover_thrust(page):
    """Issue: neutral stick thrust was 0.55 while hover needs about 0.17: z went 15 → 49 m in 2 s.
    The module's earlier pages leave holds and set-points changed (the server keeps them): hold
    position at (0, 0, 15) first and wait until the vehicle has settled there."""
    if not page.evaluate("gustlab.control.keep_position"):
        page.locator("#keep_position").click()
        page.wait_for_function("gustlab.control.keep_position === true", timeout=15_000)
    for axis, value in zip("xyz", ("0", "0", "15")):
        page.locator(f"#sp-{axis}").fill(value)
    page.locator("#sp-go").click()
    page.wait_for_function("gustlab.control.setpoint_position_m.every((v, i) => v === [0, 0, 15][i])", timeout=15_000)
    deadline = time.monotonic() + 60.0
    while True:  # settled: a second of states near the set-point altitude, barely moving vertically
        window = sample_states(page, 1.0)
        if all(abs(s["p_W"][2] - 15.0) < 1.0 and abs(s["v_W"][2]) < 0.2 for s in window):
            break
        assert time.monotonic() < deadline, [round(s["p_W"][2], 2) for s in window]
    page.locator("#keep_altitude").click()
    page.wait_for_function("gustlab.control.keep_altitude === false", timeout=15_000)
    try:
        states = sample_states(page, 2.0)
        assert all(s["status"] == "ok" for s in states)
        z0 = states[0]["p_W"][2]
        assert max(abs(s["p_W"][2] - z0) for s in states) < 1.5, [round(s["p_W"][2], 2) for s in states]
        hover = page.evaluate("gustlab.control.hover_thrust_stick")
        assert 0.1 < hover < 0.3  # thesis quad: 0.7 kg · g / 4 rotors / 10 N, as the hold gave it
    finally:  # the server keeps the holds for the module's next pages
        page.locator("#keep_altitude").click()
        page.wait_for_function("gustlab.control.keep_altitude === true", timeout=15_000)
