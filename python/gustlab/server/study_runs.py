"""``gustlab serve --study DIR``: any run of any cell of a finished study, replayed in the 3D view.

A study stores one row of δ statistics per run, not trajectories. A run is a pure function of its
cell's scenario, the study seed and its run index (common random numbers), so the server
re-simulates it — the cell's scenario rebuilt from study.json exactly as the study built it (the
base, the cell's axis settings, the study protocol) — records it at the scenario's telemetry
rate and replays the table as any telemetry file. The re-simulated run's δ mean is checked
against the study's row, so a replay never silently differs from the reported run.
"""

from __future__ import annotations

import io
import json
import math
from pathlib import Path
from types import SimpleNamespace
from typing import TYPE_CHECKING, cast

from ..config import Scenario
from ..config.overrides import _set, parse_key
from ..errors import GustlabError
from ..output import with_scenario_metadata
from ..report.load import format_label, load_study
from ..sim import Simulator
from ..study.cells import _apply_protocol
from . import protocol as P

if TYPE_CHECKING:
    from ..study.spec import StudySettings


class StudyRuns:
    def __init__(self, folder: str | Path) -> None:
        self.folder = Path(folder)
        load_study(self.folder)  # checks study.json and results.parquet (ReportInputError names the file)
        self.meta = json.loads((self.folder / "study.json").read_text(encoding="utf-8"))
        import pyarrow.parquet as pq

        t = pq.read_table(self.folder / "results.parquet").to_pydict()
        self.rows = {(int(c), int(r)): k for k, (c, r) in enumerate(zip(t["cell"], t["run_index"]))}
        self.table = t
        s = self.meta["study"]["settings"]
        self.protocol = SimpleNamespace(duration_s=float(self.meta["study"]["duration_s"]), settle=float(s["settle_s"]),
                                        seed=int(self.meta["seed"]), protocol=self.meta["protocol"])

    def info(self) -> P.StudyInfo:
        cells = []
        for c in self.meta["cells"]:
            runs = sorted(r for (cell, r) in self.rows if cell == c["cell"])
            label = ", ".join(f"{k} = {format_label(v)}" for k, v in c["labels"].items()) or "base"
            mean = [self.table["delta_pos_m_mean"][self.rows[(c["cell"], r)]] for r in runs]
            status = [int(self.table["status"][self.rows[(c["cell"], r)]]) for r in runs]
            cells.append(P.StudyCell(cell=int(c["cell"]), label=label, run_index=runs,
                                     delta_pos_mean_m=[float(x) if math.isfinite(x) else -1.0 for x in mean],
                                     status=status))
        name = self.meta["study"]["settings"].get("name") or self.folder.name
        return P.StudyInfo(name=str(name), folder=str(self.folder), seed=self.protocol.seed, cells=cells)

    def scenario(self, cell: int) -> Scenario:
        """The cell's scenario as the study built it."""
        cells = {int(c["cell"]): c for c in self.meta["cells"]}
        if cell not in cells:
            raise GustlabError(f"study_run.cell = {cell}: allowed one of {sorted(cells)}")
        data = json.loads(json.dumps(self.meta["study"]["base"]))
        for path, value in cells[cell]["overrides"].items():
            _set(data, parse_key(path), value)
        # the namespace carries the StudySettings fields _apply_protocol reads
        _apply_protocol(data, cast("StudySettings", self.protocol))
        return Scenario.model_validate(data)

    def telemetry(self, cell: int, run_index: int) -> tuple[bytes, str]:
        """The run re-simulated as a telemetry Parquet (with its scenario) and a description."""
        if (cell, run_index) not in self.rows:
            runs = sorted(r for (c, r) in self.rows if c == cell)
            raise GustlabError(f"study_run.run_index = {run_index}: cell {cell} has runs {runs[0]}–{runs[-1]}"
                               if runs else f"study_run.cell = {cell}: not in results.parquet")
        sc = self.scenario(cell)
        sim = Simulator(sc, n=1, seed=self.protocol.seed, first_run_index=run_index, threads=1)
        result = sim.run(sc.run.duration_s, record="full", measure_start_s=sc.run.measure_start_s)
        got = float(result.per_run()["delta_pos_m_mean"][0])
        want = float(self.table["delta_pos_m_mean"][self.rows[(cell, run_index)]])
        if not (math.isclose(got, want, rel_tol=1e-9, abs_tol=1e-12) or (math.isnan(got) and math.isnan(want))):
            raise GustlabError(f"cell {cell} run {run_index}: re-simulated δ_pos mean {got:.6g} m differs from the "
                               f"study's {want:.6g} m (the study was run by another gustlab version?)")
        table = with_scenario_metadata(result.telemetry_table(), sc.to_toml())
        import pyarrow.parquet as pq

        buf = io.BytesIO()
        pq.write_table(table, buf, compression="zstd")
        return buf.getvalue(), f"{self.info_label(cell)} · run {run_index} (δ_pos mean {want:.3f} m)"

    def info_label(self, cell: int) -> str:
        c = next(c for c in self.meta["cells"] if int(c["cell"]) == cell)
        return f"cell {cell}: " + (", ".join(f"{k} = {format_label(v)}" for k, v in c["labels"].items()) or "base")


