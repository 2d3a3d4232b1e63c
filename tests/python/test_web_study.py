"""``gustlab serve --study DIR``: any run of any cell replayed in the page (re-simulated with the
study's seed and run index, checked against results.parquet)."""

from __future__ import annotations

import threading
import time
from pathlib import Path

import pyarrow.parquet as pq
import pytest
import uvicorn
from playwright.sync_api import expect, sync_playwright

from gustlab.config import load_preset
from gustlab.errors import GustlabError
from gustlab.server.app import create_app
from gustlab.server.study_runs import StudyRuns
from gustlab.study import run_study, study_from_dict
from web_util import CHROMIUM_ARGS, open_page


@pytest.fixture(scope="module")
def study_dir(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("study") / "out"
    study = study_from_dict({"study": {"name": "rotors", "base": "thesis-quad", "seed": 3, "seeds": 2, "settle_s": 0.5,
                                       "measure_s": 1.0},
                             "axis": [{"path": "airframe.rotors", "values": [4, 6]}]})
    run_study(study, out, progress=False)
    return out


def test_a_replayed_run_is_the_studys_run(study_dir):
    runs = StudyRuns(study_dir)
    info = runs.info()
    assert [c.label for c in info.cells] == ["rotors = 4", "rotors = 6"] and info.cells[1].run_index == [0, 1]
    data, name = runs.telemetry(1, 1)
    table = pq.read_table(__import__("io").BytesIO(data))
    assert "rotor6_thrust_n" in table.column_names and "rotors = 6" in name
    assert table.column("t_s").to_numpy()[-1] == pytest.approx(1.5)
    with pytest.raises(GustlabError, match="run_index = 5"):
        runs.telemetry(1, 5)


def test_a_folder_that_is_no_study_is_refused(tmp_path):
    with pytest.raises(GustlabError, match="study.json"):
        StudyRuns(tmp_path)


def test_the_page_replays_a_chosen_run_of_a_chosen_cell(study_dir):
    app = create_app(load_preset("thesis-quad"), study=StudyRuns(study_dir))
    server = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=0, log_level="warning", ws="websockets-sansio",
                                           lifespan="off"))
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    while not server.started:
        time.sleep(0.02)
    base = f"http://127.0.0.1:{server.servers[0].sockets[0].getsockname()[1]}"
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path="/usr/bin/chromium", args=CHROMIUM_ARGS)
            with open_page(browser, base) as page:
                page.locator("#panel-stats summary").click()
                expect(page.locator("#study")).to_contain_text("Study rotors")
                page.locator("#study-cell").select_option("1")
                expect(page.locator("#study-run option")).to_have_count(2)
                page.locator("#study-run").select_option("1")
                page.locator("#study-replay").click()
                page.wait_for_function("gustlab.replay && gustlab.replay.active && gustlab.state.replay", timeout=20_000)
                assert page.evaluate("gustlab.view.arms.length") == 6  # the cell's hexacopter
                expect(page.locator("#replay-status")).to_contain_text("rotors = 6 · run 1")
            browser.close()
    finally:
        server.should_exit = True
        thread.join(timeout=10)
