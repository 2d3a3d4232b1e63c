"""What a new user missed (issue 16, "Missing" 1-8), seen in the built page in Chromium against a
real server: the wind, the scene, set-point plots and the horizon, fixed-rate recordings, the
layout, crash and reset, the gamepad, log-scale gains that survive a reload."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
from playwright.sync_api import expect

from server_util import running_server
from web_util import euler_deg, focus_view, open_page, pixels, wait_hover


@pytest.fixture(scope="module")
def persist(tmp_path_factory):
    return tmp_path_factory.mktemp("persist") / "last.toml"


@pytest.fixture(scope="module")
def base(persist):
    with running_server(persist) as url:
        yield url


@pytest.fixture
def page(browser, base):
    with open_page(browser, base) as pg:
        yield pg


def test_the_thesis_wind_is_shown_as_force_arrow_and_moving_streaks(page):
    s = page.evaluate("gustlab.state")
    f = s["wind_force_W_n"]
    assert s["wind_v_W"] == [0.0, 0.0, 0.0] and math.hypot(*f) > 0.01  # the thesis wind is a force
    expect(page.locator("#hud-wind")).to_contain_text(" N toward ")
    assert page.evaluate("gustlab.view.world.getObjectByName('wind-arrow').visible")
    assert page.evaluate("gustlab.view.windField.lines.visible")
    before = np.array(page.evaluate("Array.from(gustlab.view.windField.snapshot())")).reshape(-1, 3)
    # read in one evaluation: the streaks' air velocity and the State of the same frame
    air, drawn_force = (np.array(v) for v in page.evaluate(
        "[gustlab.view.streakAir_W_mps, gustlab.view.drawnState.wind_force_W_n]"))
    k = page.evaluate("gustlab.hello.wind_force_to_air_mps_per_n")
    assert k > 0 and np.allclose(air, k * drawn_force, rtol=1e-12, atol=1e-12)  # air = k · force, no air wind
    time.sleep(1.5)
    after = np.array(page.evaluate("Array.from(gustlab.view.windField.snapshot())")).reshape(-1, 3)
    d = after - before
    moved = d[np.all(np.abs(d) < 3.0, axis=1)]  # streaks that did not wrap around the box
    mean = moved.mean(axis=0)
    assert np.linalg.norm(mean[:2]) > 0.2  # they moved …
    assert np.dot(mean[:2], air[:2]) / (np.linalg.norm(mean[:2]) * np.linalg.norm(air[:2])) > 0.9  # … with the air


def test_a_gust_moves_the_streaks_with_the_air_velocity(page):
    page.locator("#panel-settings summary").click()
    n0 = page.evaluate("gustlab.hello.settings.wind.length")
    page.locator("#wind-add-type").select_option("constant")
    page.locator("#wind-add").click()
    page.locator(f"#wind-{n0}-velocity_mps-0").fill("0")
    page.locator(f"#wind-{n0}-velocity_mps-1").fill("4")
    page.locator("#apply").click()
    page.wait_for_function(f"gustlab.hello.settings.wind.length === {n0 + 1} && gustlab.state.wind_v_W[1] > 3.9",
                           timeout=15_000)
    expect(page.locator("#hud-wind")).to_contain_text("air 4.00 m/s toward 90°")
    # the streaks move with the air velocity plus the thesis force's equivalent air speed
    page.wait_for_function("""(() => { const s = gustlab.state, k = gustlab.hello.wind_force_to_air_mps_per_n;
        return Math.abs(gustlab.view.streakAir_W_mps[1] - (s.wind_v_W[1] + k * s.wind_force_W_n[1])) < 0.3
            && gustlab.view.streakAir_W_mps[1] > 3.0; })()""", timeout=15_000)
    page.locator(f"#wind-{n0}-remove").click()
    page.locator("#apply").click()
    page.wait_for_function(f"gustlab.hello.settings.wind.length === {n0}", timeout=15_000)


def test_the_scene_has_sky_ground_shadow_poles_and_a_sized_setpoint(page):
    wait_hover(page)
    page.locator("#camera").select_option("orbit")
    page.evaluate("gustlab.view.camera.position.set(gustlab.view.vehicle.getWorldPosition(new gustlab.view.camera.position.constructor()).x - 12, 16, 0)")
    time.sleep(0.5)
    top = pixels(page, box=(0.0, 0.0, 0.7, 0.05))["mean"]
    bottom = pixels(page, box=(0.0, 0.92, 0.7, 1.0))["mean"]
    assert top[2] > top[1] > top[0] and top[2] > bottom[2] + 30  # blue sky above, green-grey ground below
    names = page.evaluate("gustlab.view.world.children.map(o => o.name)")
    for n in ("sky", "grid-1m", "grid-10m", "pole", "setpoint", "shadow"):
        assert n in names
    shadow = page.evaluate("[gustlab.view.drawings[0].shadow.position.toArray(), gustlab.view.drawings[0].shadow.material.opacity]")
    p = page.evaluate("gustlab.state.p_W")
    assert shadow[0][:2] == pytest.approx(p[:2], abs=0.05) and shadow[0][2] < 0.05  # under the vehicle, on the ground
    assert 0.05 < shadow[1] < 0.45  # fainter the higher it flies
    r = page.evaluate("gustlab.view.world.getObjectByName('setpoint').children[0].scale.x")
    span = page.evaluate("gustlab.view.drawings[0].span_m")
    assert 0.2 * span < r < 0.5 * span  # a marker the size of the vehicle, not of a house


def test_plots_show_xyz_and_yaw_against_setpoints_and_the_horizon_the_attitude(page):
    labels = page.evaluate("gustlab.plots.labels")
    assert labels[0] == ["x m", "x set-point", "y m", "y set-point"]
    assert labels[1] == ["z m", "z set-point"] and labels[2] == ["yaw °", "yaw set-point"]
    assert labels[3] == ["δ_att rad/s", "δ_alt m", "δ_pos m"]
    page.locator("#panel-control summary").click()  # out of the way; the plots stay in their dock
    time.sleep(1.0)
    z, z_sp = page.evaluate("gustlab.plots.lastValues('plot-z')")
    s = page.evaluate("gustlab.state")
    assert z_sp == 15.0 and abs(z - s["p_W"][2]) < 1.0
    drawn = page.evaluate("gustlab.hud.horizon.drawn")
    roll, pitch, _ = euler_deg(page.evaluate("gustlab.state.q_WB_wxyz"))
    assert drawn["roll"] == pytest.approx(roll, abs=3.0) and drawn["pitch"] == pytest.approx(pitch, abs=3.0)
    assert page.locator("#horizon").is_visible()
    # the δ plot has its own scale for rad/s (right axis) and automatic ranges
    assert page.locator("#plot-delta .u-axis").count() == 3


def boxes_overlap(a, b) -> bool:
    return not (a["x"] + a["width"] <= b["x"] or b["x"] + b["width"] <= a["x"] or
                a["y"] + a["height"] <= b["y"] or b["y"] + b["height"] <= a["y"])


def test_layout_fits_1280x720_and_a_narrow_screen(browser, base):
    with open_page(browser, base, 1280, 720) as page:
        panel = page.locator("#panels").bounding_box()
        for pid in ("plot-xy", "plot-z", "plot-yaw", "plot-delta", "plot-wind"):
            b = page.locator(f"#{pid}").bounding_box()
            assert b["y"] + b["height"] <= 720 and b["x"] >= 0  # every plot on screen, no scrolling
            assert not boxes_overlap(b, panel)
        page.evaluate("""gustlab.conn.sendRaw('{"type": "manual", "thrust": 5}')""")
        expect(page.locator("#error")).to_be_visible()
        assert not boxes_overlap(page.locator("#error").bounding_box(), panel)  # the banner never covers the panel
        page.locator("#panel-toggle").click()
        expect(page.locator("#panels")).to_be_hidden()
        page.locator("#panel-toggle").click()
        expect(page.locator("#panels")).to_be_visible()
    with open_page(browser, base, 400, 800) as page:
        expect(page.locator("#panels")).to_be_hidden()  # a phone sees the view first
        expect(page.locator("#plots")).to_be_hidden()
        page.locator("#panel-toggle").click()
        b = page.locator("#panels").bounding_box()
        assert b["width"] <= 400 and b["height"] <= 0.6 * 800 and b["y"] > 300  # a drawer over the lower part
        assert page.locator("#hud").bounding_box()["y"] < 100


def test_a_crash_is_explained_and_backspace_resets(page):
    wait_hover(page)
    page.locator("#keep_altitude").click()
    page.wait_for_function("gustlab.control.keep_altitude === false", timeout=15_000)
    focus_view(page)
    page.keyboard.down("f")  # thrust far below hover: it falls
    page.wait_for_function("gustlab.state.status === 'crashed'", timeout=30_000)
    page.keyboard.up("f")
    expect(page.locator("#crash")).to_be_visible()
    expect(page.locator("#crash")).to_contain_text("Crashed")
    expect(page.locator("#crash")).to_contain_text("Backspace")
    expect(page.locator("#hud-speed")).to_contain_text("speed – m/s")  # no stale numbers
    expect(page.locator("#hud-thrust")).to_contain_text("thrust – N")
    page.keyboard.press("Backspace")
    page.wait_for_function("gustlab.state.status === 'ok' && gustlab.state.t_s < 1.0", timeout=20_000)
    expect(page.locator("#crash")).to_be_hidden()


FAKE_PAD = """
window.__pad = { id: "Test pad (STANDARD GAMEPAD)", index: 0, connected: true, mapping: "standard", timestamp: 0,
  axes: [0, 0, 0, 0], buttons: Array.from({ length: 17 }, () => ({ pressed: false, touched: false, value: 0 })) };
navigator.getGamepads = () => [window.__pad, null, null, null];
window.__press = (i, down) => { window.__pad.buttons[i] = { pressed: down, touched: down, value: down ? 1 : 0 }; };
"""


def test_gamepad_indicator_buttons_inversion_and_a_yaw_that_stays_flying(browser, base):
    with open_page(browser, base, init_script=FAKE_PAD) as page:
        expect(page.locator("#pad-status")).to_contain_text("gamepad connected: Test pad")
        wait_hover(page)
        page.evaluate("window.__pad.axes[0] = -0.5")  # half left stick for 0.6 s (issue: rolled −103°)
        time.sleep(0.6)
        page.evaluate("window.__pad.axes[0] = 0")
        rolls = []
        for _ in range(20):
            s = page.evaluate("gustlab.state")
            rolls.append(abs(euler_deg(s["q_WB_wxyz"])[0]))
            time.sleep(0.1)
        assert s["status"] == "ok" and max(rolls) < 20
        yaw_rate_sign = []
        for invert in (False, True):
            if invert:
                page.locator("#pad-invert-yaw").check()
            yaw0 = euler_deg(page.evaluate("gustlab.state.q_WB_wxyz"))[2]
            page.evaluate("window.__pad.axes[0] = -1")  # left stick left
            page.wait_for_function(f"Math.abs(2 * Math.atan2(gustlab.state.q_WB_wxyz[3], gustlab.state.q_WB_wxyz[0]) "
                                   f"* 180 / Math.PI - {yaw0}) > 10", timeout=15_000)  # heading moved 10°
            yaw_rate_sign.append(math.copysign(1, euler_deg(page.evaluate("gustlab.state.q_WB_wxyz"))[2] - yaw0))
            page.evaluate("window.__pad.axes[0] = 0")
            time.sleep(3.0)  # the thesis yaw hold brings the heading back
        assert yaw_rate_sign == [1.0, -1.0]  # left yaws CCW (+z), inverted it yaws CW
        assert page.evaluate("JSON.parse(localStorage.getItem('gustlab.pad.invert')).yaw") is True
        page.evaluate("window.__press(0, true)")  # A: keep altitude off
        page.wait_for_function("gustlab.control.keep_altitude === false", timeout=15_000)
        page.evaluate("window.__press(0, false)")
        time.sleep(0.4)
        page.evaluate("window.__press(0, true)")  # and on again
        page.wait_for_function("gustlab.control.keep_altitude === true", timeout=15_000)
        page.evaluate("window.__press(0, false)")
        cam = page.evaluate("gustlab.view.cameraMode")
        page.evaluate("window.__press(3, true)")  # Y: next camera
        page.wait_for_function(f"gustlab.view.cameraMode !== '{cam}'", timeout=15_000)
        page.evaluate("window.__press(3, false)")
        page.evaluate("window.__press(8, true)")  # Back: reset
        page.wait_for_function("gustlab.state.t_s < 1.0", timeout=15_000)
        page.evaluate("window.__press(8, false)")
        page.evaluate("localStorage.removeItem('gustlab.pad.invert')")


def test_gains_use_a_log_slider_and_survive_a_reload(browser, base, persist):
    from gustlab.config import load_scenario

    with open_page(browser, base) as page:
        page.locator("#panel-pid summary").click()
        slider = page.locator("#pid-attitude-kd")
        assert (slider.get_attribute("min"), slider.get_attribute("max")) == ("-2", "2")  # 0.01× … 100×
        kd0 = page.evaluate("gustlab.control.gains.thesis_pid.attitude.kd")
        slider.fill("-0.5")
        want = float(f"{kd0 * 10 ** -0.5:.4g}")
        page.wait_for_function(f"gustlab.control.gains.thesis_pid.attitude.kd === {want}", timeout=15_000)
        slider.fill("-2")
        page.wait_for_function(f"gustlab.control.gains.thesis_pid.attitude.kd === {kd0 / 100:.4g}", timeout=15_000)
        page.locator("#pidn-attitude-kd").fill(str(want))
        page.locator("#pidn-attitude-kd").press("Enter")
        page.wait_for_function(f"gustlab.control.gains.thesis_pid.attitude.kd === {want}", timeout=15_000)
    with open_page(browser, base) as page:  # a reload: a new session
        assert page.evaluate("gustlab.control.gains.thesis_pid.attitude.kd") == want
        assert load_scenario(persist).control.thesis_pid.attitude.kd == want  # and a server restart
        page.locator("#panel-pid summary").click()
        page.locator("#pidn-attitude-kd").fill(str(kd0))
        page.locator("#pidn-attitude-kd").press("Enter")
        page.wait_for_function(f"gustlab.control.gains.thesis_pid.attitude.kd === {kd0}", timeout=15_000)
