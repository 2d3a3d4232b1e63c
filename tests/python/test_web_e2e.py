"""End to end: the built page in Chromium (Playwright, /usr/bin/chromium) against a real server."""

from __future__ import annotations

import statistics
import time

import pytest
from playwright.sync_api import expect, sync_playwright

from server_util import running_server

CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--enable-unsafe-swiftshader"]


@pytest.fixture(scope="module")
def base(tmp_path_factory):
    with running_server(tmp_path_factory.mktemp("persist") / "last.toml") as url:
        yield url


@pytest.fixture(scope="module")
def browser():
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path="/usr/bin/chromium", args=CHROMIUM_ARGS)
        yield b
        b.close()


@pytest.fixture
def page(browser, base):
    ctx = browser.new_context(viewport={"width": 1280, "height": 800}, accept_downloads=True)
    pg = ctx.new_page()
    errors: list[str] = []
    pg.on("pageerror", lambda e: errors.append(str(e)))
    pg.goto(base)
    pg.wait_for_function("window.gustlab && gustlab.hello && gustlab.states > 10", timeout=20_000)
    yield pg
    ctx.close()
    assert not errors, errors


def js(page, expr: str):
    return page.evaluate(expr)


def test_page_loads_and_the_vehicle_hovers(page):
    time.sleep(4.0)
    s = js(page, "gustlab.state")
    fps = js(page, "gustlab.fps")
    print(f"page: {fps:.1f} fps headless (software WebGL)")
    assert s["status"] == "ok" and 13.0 < s["p_W"][2] < 17.0
    assert js(page, "gustlab.view.arms.length") == 4
    expect(page.locator("#hud")).to_contain_text("altitude")
    expect(page.locator(".keys")).to_contain_text("W / S")


def test_key_presses_move_the_vehicle(page):
    x0 = js(page, "gustlab.state.p_W[0]")
    page.locator("#view canvas").click(position={"x": 200, "y": 500})
    page.keyboard.down("w")
    time.sleep(1.5)
    page.keyboard.up("w")
    sp = js(page, "gustlab.control.setpoint_position_m")
    assert sp[0] > 2.0  # the held key moved the set-point (3 m/s)
    page.wait_for_function(f"gustlab.state.p_W[0] > {x0} + 1.0", timeout=15_000)
    lat = js(page, "gustlab.latencyMs")
    print(f"input → first state with it applied: median {statistics.median(lat):.1f} ms over {len(lat)} inputs")


def test_mode_toggles_reach_the_server(page):
    page.locator("#keep_position").click()
    page.wait_for_function("gustlab.control.keep_position === false", timeout=5_000)
    page.locator("#keep_altitude").click()
    page.wait_for_function("gustlab.control.keep_altitude === false", timeout=5_000)
    page.locator("#keep_altitude").click()
    page.wait_for_function("gustlab.control.keep_altitude === true", timeout=5_000)


def test_apply_six_rotors_redraws_six_arms_and_changes_the_physics(page):
    hover4 = js(page, "gustlab.hello.model.hover_thrust_per_rotor_n")
    page.locator("#panel-settings summary").click()
    page.locator("#set-rotors").fill("6")
    page.locator("#apply").click()
    page.wait_for_function("gustlab.view.arms.length === 6 && gustlab.state.rotor_thrust_n.length === 6",
                           timeout=10_000)
    m = js(page, "gustlab.hello.model")
    assert m["rotors"] == 6 and m["mass_kg"] == pytest.approx(0.2 + 6 * 0.125)
    assert m["hover_thrust_per_rotor_n"] == pytest.approx(0.95 * 9.81 / 6, rel=0.01) != hover4
    # a bad Apply is rejected with a visible error and the 6-rotor vehicle stays
    page.locator("#set-rotors").fill("13")
    page.locator("#apply").click()
    expect(page.locator("#error")).to_be_visible()
    expect(page.locator("#error")).to_contain_text("airframe.rotors")
    time.sleep(0.5)
    assert js(page, "gustlab.view.arms.length") == 6 and js(page, "gustlab.state.status") == "ok"


def test_pid_slider_changes_the_gains_the_server_uses(page):
    page.locator("#panel-pid summary").click()
    page.locator("#pid-altitude-kp").fill("3")
    page.wait_for_function("gustlab.control.thesis_pid.altitude.kp === 3", timeout=5_000)
    page.locator("#pidn-position-kd").fill("40")
    page.locator("#pidn-position-kd").press("Enter")
    page.wait_for_function("gustlab.control.thesis_pid.position.kd === 40", timeout=5_000)


def test_recording_downloads_a_csv_with_rows(page, tmp_path):
    page.locator("#panel-stats summary").click()
    page.locator("#rec-start").click()
    time.sleep(1.0)
    page.locator("#rec-stop").click()
    expect(page.locator("#rec-status")).to_contain_text("rows recorded")
    with page.expect_download() as info:
        page.locator("#dl-csv").click()
    path = tmp_path / "rec.csv"
    info.value.save_as(path)
    lines = path.read_text().strip().splitlines()
    assert "delta_alt_m" in lines[0] and len(lines) > 20


def test_invalid_message_is_rejected_with_a_visible_error(page):
    js(page, """gustlab.conn.sendRaw('{"type": "manual", "thrust": 5}')""")
    expect(page.locator("#error")).to_be_visible()
    expect(page.locator("#error")).to_contain_text("thrust")
    n = js(page, "gustlab.states")
    page.wait_for_function(f"gustlab.states > {n} + 10", timeout=5_000)  # still streaming
