"""End to end: the built page in Chromium (Playwright, /usr/bin/chromium) against a real server."""

from __future__ import annotations

import statistics
import time

import numpy as np
import pytest
from playwright.sync_api import expect

from server_util import fly_telemetry, running_server
from web_util import focus_view

CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--enable-unsafe-swiftshader"]


@pytest.fixture(scope="module")
def persist(tmp_path_factory):
    return tmp_path_factory.mktemp("persist") / "last.toml"


@pytest.fixture(scope="module")
def base(persist):
    with running_server(persist) as url:
        yield url


@pytest.fixture
def page(browser, base):
    ctx = browser.new_context(viewport={"width": 1280, "height": 800}, accept_downloads=True)
    pg = ctx.new_page()
    errors: list[str] = []
    pg.on("pageerror", lambda e: errors.append(str(e)))
    pg.goto(base)
    pg.wait_for_function("() => window.gustlab && gustlab.hello && gustlab.states > 10", timeout=20_000)
    yield pg
    ctx.close()
    assert not errors, errors


# Predicates are arrow functions: Playwright evaluates a bare expression string with eval, which the
# page's Content-Security-Policy (script-src 'self') forbids.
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
    focus_view(page)
    page.keyboard.down("w")
    time.sleep(1.5)
    page.keyboard.up("w")
    sp = js(page, "gustlab.control.setpoint_position_m")
    assert sp[0] > 2.0  # the held key moved the set-point (3 m/s)
    page.wait_for_function(f"() => gustlab.state.p_W[0] > {x0} + 1.0", timeout=15_000)
    lat = js(page, "gustlab.latencyMs")
    print(f"input → first state with it applied: median {statistics.median(lat):.1f} ms over {len(lat)} inputs")


def test_mode_toggles_reach_the_server(page):
    page.locator("#keep_position").click()
    page.wait_for_function("() => gustlab.control.keep_position === false", timeout=5_000)
    page.locator("#keep_altitude").click()
    page.wait_for_function("() => gustlab.control.keep_altitude === false", timeout=5_000)
    page.locator("#keep_altitude").click()
    page.wait_for_function("() => gustlab.control.keep_altitude === true", timeout=5_000)


def test_apply_six_rotors_redraws_six_arms_and_changes_the_physics(page):
    hover4 = js(page, "gustlab.hello.model.hover_thrust_per_rotor_n")
    page.locator("#panel-settings summary").click()
    page.locator("#set-rotors").fill("6")
    page.locator("#apply").click()
    page.wait_for_function("() => gustlab.view.arms.length === 6 && gustlab.state.rotor_thrust_n.length === 6",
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


def test_settings_inputs_come_from_the_schema_and_refuse_what_it_refuses(page):
    # Issue 16: "rotors 6.6" was rounded to 7 silently; an empty field was sent as 0 or null.
    page.locator("#panel-settings summary").click()
    fields = {f["name"]: f for f in js(page, "gustlab.hello.settings_fields")}
    arm = page.locator("#set-arm")
    assert float(arm.get_attribute("max")) == fields["arm_length_m"]["max"]
    assert float(page.locator("#set-rotors").get_attribute("min")) == fields["rotors"]["min"] == 3
    rotors_before = js(page, "gustlab.hello.model.rotors")
    page.locator("#set-rotors").fill("6.6")
    page.locator("#apply").click()
    expect(page.locator("#error")).to_contain_text("airframe.rotors = 6.6: not an integer")
    page.locator("#set-rotors").fill(str(rotors_before))
    page.locator("#set-payload").fill("")
    page.locator("#apply").click()
    expect(page.locator("#error")).to_contain_text("airframe.payload_kg: empty")
    time.sleep(0.5)
    assert js(page, "gustlab.hello.model.rotors") == rotors_before  # nothing was applied
    assert [c["name"] for c in js(page, "gustlab.hello.controllers")] == [
        "thesis-pid", "pid", "se3", "indi", "open-loop"]
    options = page.locator("#pid-controller option").evaluate_all("os => os.map(o => o.value)")
    assert options == ["thesis-pid", "pid", "se3", "indi"]  # the controllers with gains


def test_pid_slider_changes_the_gains_the_server_uses(page):
    page.locator("#panel-pid summary").click()
    page.locator("#pid-altitude-kp").fill("1")  # log scale: one decade above the starting gain 2
    page.wait_for_function("gustlab.control.gains.thesis_pid.altitude.kp === 20", timeout=5_000)
    page.locator("#pidn-position-kd").fill("40")
    page.locator("#pidn-position-kd").press("Enter")
    page.wait_for_function("() => gustlab.control.gains.thesis_pid.position.kd === 40", timeout=5_000)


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
    # replaying it shows the recorded samples
    page.locator("#replay-recording").click()
    page.wait_for_function("() => gustlab.state.replay && gustlab.replay.source === \"this session's recording\"",
                           timeout=5_000)
    import pyarrow.csv as pacsv

    rec = pacsv.read_csv(path)
    t_s, p_W = js(page, "[gustlab.state.t_s, gustlab.state.p_W]")
    k = int(np.flatnonzero(np.abs(rec.column("t_s").to_numpy() - t_s) < 1e-9)[0])
    assert p_W == pytest.approx([rec.column(c)[k].as_py() for c in ("x_m", "y_m", "z_m")], abs=1e-9)
    page.locator("#replay-stop").click()
    page.wait_for_function("() => gustlab.state.replay === false", timeout=5_000)


def test_invalid_message_is_rejected_with_a_visible_error(page):
    js(page, """gustlab.conn.sendRaw('{"type": "manual", "thrust": 5}')""")
    expect(page.locator("#error")).to_be_visible()
    expect(page.locator("#error")).to_contain_text("thrust")
    n = js(page, "gustlab.states")
    page.wait_for_function(f"() => gustlab.states > {n} + 10", timeout=5_000)  # still streaming


@pytest.fixture(scope="module")
def octo_flight(tmp_path_factory):
    """3 s of the thesis octocopter from `gustlab fly` (its Parquet names the airframe)."""
    import pyarrow.parquet as pq

    path = fly_telemetry(tmp_path_factory.mktemp("fly"), "thesis-octo", 3.0)
    table = pq.read_table(path)
    return path, {c: table.column(c).to_numpy() for c in ("t_s", "x_m", "y_m", "z_m", "qw", "qx", "qy", "qz")}


POSE = """[gustlab.state.replay, gustlab.state.t_s, gustlab.state.p_W, gustlab.state.q_WB_wxyz, gustlab.view.drawnT_s,
           gustlab.view.vehicle.position.toArray(), gustlab.view.vehicle.quaternion.toArray()]"""


def test_replay_of_a_fly_parquet_moves_the_drawn_vehicle_along_the_recorded_path(page, octo_flight):
    path, rec = octo_flight
    page.locator("#panel-stats summary").click()
    page.locator("#replay-file").set_input_files(path)
    page.locator("#replay-load").click()
    page.wait_for_function("() => gustlab.replay && gustlab.replay.active && gustlab.state.replay", timeout=10_000)
    assert js(page, "gustlab.view.arms.length") == 8  # the file's octocopter, not the live vehicle
    expect(page.locator("#replay-status")).to_contain_text("thesis-octo")
    expect(page.locator("#hud")).to_contain_text("REPLAY")
    poses = []
    for _ in range(12):
        poses.append(js(page, POSE))
        time.sleep(0.12)
    sample = lambda t: int(np.flatnonzero(np.abs(rec["t_s"] - t) < 1e-9)[0])  # noqa: E731 — a row of the file
    for replay, t_s, p_W, q, drawn_t, drawn_p, drawn_q in poses:
        k = sample(t_s)  # the streamed state is the file's sample at its time …
        assert replay and p_W == [rec["x_m"][k], rec["y_m"][k], rec["z_m"][k]]
        assert q == [rec["qw"][k], rec["qx"][k], rec["qy"][k], rec["qz"][k]]
        d = sample(drawn_t)  # … and the 3D view draws the vehicle at the file's pose (three.js: x y z w)
        assert drawn_p == pytest.approx([rec["x_m"][d], rec["y_m"][d], rec["z_m"][d]], abs=1e-9)
        assert drawn_q == pytest.approx([rec["qx"][d], rec["qy"][d], rec["qz"][d], rec["qw"][d]], abs=1e-9)
    assert poses[-1][1] - poses[0][1] > 0.8 and poses[-1][2][2] > poses[0][2][2] + 0.5  # it climbs in time
    assert js(page, "gustlab.view.trailCount") > 10
    # pause and scrub: the pose is the file's sample at the chosen time
    page.locator("#replay-pause").click()
    page.locator("#replay-seek").fill("1.5")
    page.wait_for_function("() => gustlab.state.paused && Math.abs(gustlab.state.t_s - 1.5) < 0.011", timeout=5_000)
    _, t_s, p_W, *_ = js(page, POSE)
    k = int(np.flatnonzero(rec["t_s"] <= t_s + 1e-9)[-1])
    assert p_W == [rec["x_m"][k], rec["y_m"][k], rec["z_m"][k]]
    # back to live: the live vehicle again, paused, and Resume continues it
    page.locator("#replay-stop").click()
    page.wait_for_function("() => gustlab.state.replay === false && gustlab.view.arms.length === gustlab.hello.model.rotors",
                           timeout=5_000)
    t_live = js(page, "gustlab.state.t_s")
    page.locator("#resume").click()  # the Control panel is open from the start
    page.wait_for_function(f"() => gustlab.state.t_s > {t_live} + 0.5", timeout=5_000)


def test_replay_of_a_bad_file_shows_a_visible_error(page, tmp_path):
    bad = tmp_path / "telemetry.csv"
    bad.write_text("t_s,x_m,y_m,z_m,qx,qy,qz\n0,0,0,0,0,0,0\n")
    page.locator("#panel-stats summary").click()
    page.locator("#replay-file").set_input_files(bad)
    page.locator("#replay-load").click()
    expect(page.locator("#error")).to_be_visible()
    expect(page.locator("#error")).to_contain_text("missing column qw")
    expect(page.locator("#replay-status")).to_contain_text("rejected")
    n = js(page, "gustlab.states")
    page.wait_for_function(f"() => gustlab.states > {n} + 10 && gustlab.state.replay === false", timeout=5_000)


def test_controller_switch_in_the_pid_panel_changes_the_servers_controller(page):
    page.locator("#panel-pid summary").click()
    assert js(page, "gustlab.control.controller") == "thesis-pid"
    expect(page.locator("#pid-rate-kp")).to_have_count(0)  # the thesis-pid has no rate loop
    page.locator("#pid-controller").select_option("pid")
    page.wait_for_function("() => gustlab.control.controller === 'pid'", timeout=5_000)
    for loop in ("position", "altitude", "attitude", "yaw", "rate", "yaw_rate"):
        for k in ("kp", "ki", "kd"):
            expect(page.locator(f"#pid-{loop}-{k}")).to_have_count(1)
            expect(page.locator(f"#pidn-{loop}-{k}")).to_have_count(1)
    page.locator("#pidn-rate-kp").fill("30")
    page.locator("#pidn-rate-kp").press("Enter")
    page.wait_for_function("() => gustlab.control.gains.pid.rate.kp === 30", timeout=5_000)
    page.locator("#pid-controller").select_option("se3")  # its PID tables: position and altitude
    page.wait_for_function("() => gustlab.control.controller === 'se3'", timeout=5_000)
    expect(page.locator("#pid-shown")).to_contain_text("se3 gains")
    expect(page.locator("#pid-position-kp")).to_have_count(1)
    expect(page.locator("#pid-rate-kp")).to_have_count(0)
    page.locator("#pidn-altitude-kp").fill("2.5")
    page.locator("#pidn-altitude-kp").press("Enter")
    page.wait_for_function("() => gustlab.control.gains.se3.altitude.kp === 2.5", timeout=5_000)
    time.sleep(1.0)
    assert js(page, "gustlab.state.status") == "ok"
    page.locator("#pid-controller").select_option("thesis-pid")
    page.wait_for_function("() => gustlab.control.controller === 'thesis-pid'", timeout=5_000)
    expect(page.locator("#pid-rate-kp")).to_have_count(0)


def test_the_gains_panel_sets_a_number_of_se3_live_from_the_schemas_fields(page):
    """After a switch to se3 the panel shows its table as Hello.gain_fields describes it: every
    number has a slider and a box (doc and unit as title); the box and the slider set rate_kw on
    the server, a value outside the schema's range is refused by name and changes nothing."""
    page.locator("#panel-pid summary").click()
    page.locator("#pid-controller").select_option("se3")
    page.wait_for_function("() => gustlab.control.controller === 'se3'", timeout=5_000)
    fields = js(page, "gustlab.hello.gain_fields.se3")
    numbers = [f for f in fields if f["kind"] == "float"]
    assert {f["name"] for f in numbers} >= {"attitude_kr", "rate_kw", "yaw_kr", "yaw_kw", "integral_limit_mps2"}
    for f in numbers:
        expect(page.locator(f"#pid-{f['name']}")).to_have_count(1)
        expect(page.locator(f"#pidn-{f['name']}")).to_have_count(1)
    rate = next(f for f in numbers if f["name"] == "rate_kw")
    box = page.locator("#pidn-rate_kw")
    assert rate["doc"] in box.get_attribute("title") and rate["unit"] in box.get_attribute("title")
    kw0 = js(page, "gustlab.control.gains.se3.rate_kw")
    box.fill("12.5")
    box.press("Enter")
    page.wait_for_function("() => gustlab.control.gains.se3.rate_kw === 12.5", timeout=5_000)
    page.locator("#pid-rate_kw").fill("-1")  # log scale: a decade below the value the panel was built with
    want = float(f"{kw0 / 10:.4g}")
    page.wait_for_function(f"() => Math.abs(gustlab.control.gains.se3.rate_kw - {want}) < 1e-9", timeout=5_000)
    box.fill("-3")
    box.press("Enter")
    expect(page.locator("#error")).to_contain_text("control.se3.rate_kw = -3: allowed 0 ≤ rate_kw ≤ 1000000")
    time.sleep(0.5)
    assert js(page, "gustlab.control.gains.se3.rate_kw") == pytest.approx(want)  # unchanged
    assert js(page, "gustlab.state.status") == "ok"
    box.fill(str(kw0))
    box.press("Enter")
    page.wait_for_function(f"() => gustlab.control.gains.se3.rate_kw === {kw0}", timeout=5_000)
    page.locator("#pid-controller").select_option("thesis-pid")
    page.wait_for_function("() => gustlab.control.controller === 'thesis-pid'", timeout=5_000)
    expect(page.locator("#pid-rate_kw")).to_have_count(0)  # rebuilt for the thesis-pid's table


def test_switching_to_indi_keeps_the_vehicle_flying_and_refuses_a_filter_above_nyquist(page):
    """The thesis quadrotor (50 Hz control) switched to indi live: it flies to its set-point;
    its filter cut-off is one of the panel's numbers, and 30 Hz (above half the control rate) is
    refused naming both fields, the vehicle still flying on the 10 Hz filter."""
    page.locator("#panel-pid summary").click()
    page.wait_for_function("() => gustlab.state && gustlab.state.t_s > 3", timeout=20_000)
    page.locator("#pid-controller").select_option("indi")
    page.wait_for_function("() => gustlab.control.controller === 'indi'", timeout=5_000)
    expect(page.locator("#pidn-filter_cutoff_hz")).to_have_count(1)
    assert js(page, "gustlab.control.gains.indi.filter_cutoff_hz") == 10.0
    box = page.locator("#pidn-filter_cutoff_hz")
    box.fill("30")
    box.press("Enter")
    expect(page.locator("#error")).to_contain_text("control.indi.filter_cutoff_hz")
    expect(page.locator("#error")).to_contain_text("control.rate_hz = 50")
    # Whatever the earlier tests of this module left (gains, set-point, holds), with every hold on
    # indi brings the vehicle to its set-point and keeps it there.
    for mode in ("keep_attitude", "keep_altitude", "keep_position"):
        if not js(page, f"gustlab.control.{mode}"):
            page.locator(f"#{mode}").click()
            page.wait_for_function(f"() => gustlab.control.{mode} === true", timeout=5_000)
    page.wait_for_function("""() => {
        const p = gustlab.state.p_W, sp = gustlab.control.setpoint_position_m;
        return Math.hypot(p[0] - sp[0], p[1] - sp[1], p[2] - sp[2]) < 0.2;
    }""", timeout=30_000)
    assert js(page, "gustlab.control.gains.indi.filter_cutoff_hz") == 10.0
    assert js(page, "gustlab.state.status") == "ok"


def test_adding_a_second_wind_component_changes_the_servers_config(page, persist):
    from gustlab.config import load_scenario

    page.locator("#panel-settings summary").click()
    n0 = js(page, "gustlab.hello.settings.wind.length")
    page.locator("#wind-add-type").select_option("gust")
    page.locator("#wind-add").click()
    page.locator(f"#wind-{n0}-amplitude_mps").fill("4")
    page.locator("#apply").click()
    page.wait_for_function(f"() => gustlab.hello.settings.wind.length === {n0 + 1}", timeout=10_000)
    assert js(page, f"gustlab.hello.settings.wind[{n0}]") == {
        "type": "gust", "amplitude_mps": 4.0, "direction_deg": 0.0, "start_s": 5.0, "rise_time_s": 1.0, "hold": False}
    assert [w.type for w in load_scenario(persist).wind][-1] == "gust"  # the server's scenario, as saved
    page.locator(f"#wind-{n0}-rise_time_s").fill("0")
    page.locator("#apply").click()
    expect(page.locator("#error")).to_be_visible()
    expect(page.locator("#error")).to_contain_text(f"wind[{n0}].rise_time_s")
    page.locator(f"#wind-{n0}-remove").click()
    page.locator("#apply").click()
    page.wait_for_function(f"() => gustlab.hello.settings.wind.length === {n0}", timeout=10_000)
