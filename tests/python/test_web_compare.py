"""Compare mode in the built page (Chromium, real server): four designs in one wind, drawn side by
side in their colours, their δ plots overlaid, a live table; then back to the single vehicle."""

from __future__ import annotations

import json
import time

import pytest
from playwright.sync_api import expect

from web_util import open_page

DESIGNS = [{"name": "quad", "rotors": 4}, {"name": "hexa", "rotors": 6}, {"name": "octo", "rotors": 8},
           {"name": "quad pid", "rotors": 4, "controller": "pid"}]


def test_four_designs_fly_in_one_wind_side_by_side_with_a_live_table(browser, base):
    with open_page(browser, base) as page:
        page.locator("#panel-compare summary").click()
        page.locator("#compare-designs").fill("\n".join(json.dumps(d) for d in DESIGNS))
        page.locator("#compare-start").click()
        page.wait_for_function("gustlab.compare && gustlab.compareStates.length === 4", timeout=15_000)
        expect(page.locator("#compare-status")).to_contain_text("comparing 4 designs in one wind")
        assert page.evaluate("gustlab.view.drawings.map(d => d.arms.length)") == [4, 6, 8, 4]
        time.sleep(3.0)
        states = page.evaluate("gustlab.compareStates")
        assert len({json.dumps(s["wind_force_W_n"]) for s in states}) == 1  # one wind realisation
        assert len({round(s["p_W"][2], 6) for s in states}) > 1  # … flown differently
        ys = page.evaluate("gustlab.view.drawings.map(d => d.group.position.y)")
        assert ys == sorted(ys, reverse=True) and ys[0] - ys[-1] > 5.0  # side by side, 2 m apart
        labels = page.evaluate("gustlab.plots.labels[3]")
        assert len(labels) == 12 and labels[0].startswith("quad ") and labels[3].startswith("hexa ")  # δ overlaid
        rows = page.locator("#compare-table tbody tr")
        expect(rows).to_have_count(4)
        expect(rows.nth(1)).to_contain_text("hexa")
        page.wait_for_function("""[...document.querySelectorAll('#compare-table tbody tr')]
            .every(r => parseFloat(r.cells[3].textContent) > 0 && r.cells[5].textContent === 'ok')""", timeout=20_000)
        # the table is text: it changes a few times a second, not at every one of the 60 states a second
        changes = page.evaluate("""() => new Promise((res) => { let n = 0;
            const o = new MutationObserver(() => n++);
            o.observe(document.querySelector('#compare-table tbody'), { subtree: true, childList: true, characterData: true });
            setTimeout(() => { o.disconnect(); res(n); }, 2000); })""")
        assert 2 <= changes <= 12, changes
        page.locator("#compare-stop").click()
        page.wait_for_function("gustlab.compare === null && gustlab.view.drawings.length === 1", timeout=20_000)


def test_a_bad_design_is_rejected_naming_its_field(browser, base):
    with open_page(browser, base) as page:
        page.locator("#panel-compare summary").click()
        page.locator("#compare-designs").fill('{"name": "a"}\n{"name": "b", "rotors": 13}')
        page.locator("#compare-start").click()
        expect(page.locator("#error")).to_contain_text("designs[1].airframe.rotors")
        assert page.evaluate("gustlab.compare") is None


def test_ghosts_overlay_the_designs_on_one_setpoint(browser, base):
    with open_page(browser, base) as page:
        page.locator("#panel-compare summary").click()
        page.locator("#compare-designs").fill('{"name": "quad"}\n{"name": "hexa", "rotors": 6}')
        page.locator("#compare-ghosts").check()
        page.locator("#compare-start").click()
        page.wait_for_function("gustlab.compare && gustlab.compareStates.length === 2", timeout=15_000)
        time.sleep(1.0)
        drawn = page.evaluate("gustlab.view.drawings.map(d => d.group.position.toArray())")
        flown = page.evaluate("gustlab.compareStates.map(s => s.p_W)")
        for d, f in zip(drawn, flown):
            assert d[:2] == pytest.approx(f[:2], abs=0.5)  # drawn where it flies: one set-point, no side offsets
        assert page.evaluate("gustlab.view.drawings[1].group.children[0].material.opacity") < 1  # translucent
        page.locator("#compare-stop").click()
        page.wait_for_function("gustlab.compare === null", timeout=20_000)
