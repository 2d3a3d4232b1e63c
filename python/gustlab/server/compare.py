"""Compare mode: 2–6 designs flown together in one wind realisation.

Each design is the session's scenario with a few changes (rotors, tilt, arm length, payload,
controller) and is its own :class:`~gustlab.Simulator` of N = 1: the engine takes one model per
batch, so the designs are stepped one batch each, all with the scenario's seed and run index 0 —
common random numbers: the wind's random stream is the same for every design, and the thesis
wind, which depends only on time and that stream, is the same realisation. Every design gets the
same steps, sticks, set-point and holds. Running δ statistics are taken at the recording rate.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..config import Scenario
from ..errors import ConfigError
from ..sim import Simulator
from . import protocol as P
from .flight import interactive
from .samples import SampleView
from .settings import model_of


def design_scenario(base: Scenario, d: P.Design, index: int) -> Scenario:
    """``base`` with the design's changes, validated (errors name ``designs[i].<field>``)."""
    air: dict[str, Any] = {}
    for k in ("rotors", "tilt_deg", "arm_length_m", "payload_kg"):
        v = getattr(d, k)
        if v is not None:
            air[k] = v
    if air.get("rotors") == 3:
        air["yaw_servo"] = {"enabled": True}  # a tricopter yaws with its servo
    upd: dict[str, Any] = {"meta": {"name": d.name}}
    if air:
        upd["airframe"] = air
    if d.controller is not None:
        upd["control"] = {"controller": d.controller}
    try:
        return interactive(base.with_updates(upd))
    except ConfigError as err:
        p = err.problems[0]
        raise ConfigError(f"designs[{index}].{p.field}", p.value, p.allowed, reason=p.reason) from None


class Compare:
    def __init__(self, base: Scenario, msg: P.CompareStart) -> None:
        scenarios = [design_scenario(base, d, i) for i, d in enumerate(msg.designs)]
        self.names = [d.name for d in msg.designs]
        self.ghosts = msg.ghosts
        self.seed = base.run.seed
        self.sims: list[Simulator] = []
        for i, sc in enumerate(scenarios):
            try:
                self.sims.append(Simulator(sc, n=1, seed=self.seed, first_run_index=0, threads=1))
            except ConfigError as err:
                p = err.problems[0]
                raise ConfigError(f"designs[{i}].{p.field}", p.value, p.allowed, reason=p.reason) from None
        self.views = [SampleView(s) for s in self.sims]
        self.samples = [v.now(s, None) for v, s in zip(self.views, self.sims)]
        self._sums = np.zeros((len(self.sims), 4))  # Σδ_att², Σδ_alt², Σδ_pos², max δ_pos
        self._count = 0
        self.message_states: list[P.State] = []

    def status(self) -> P.CompareStatus:
        designs = [P.CompareDesignInfo(name=n, controller=s.scenario.control.controller, rotors=s.n_rotors,
                                       mass_kg=float(s.model_info["mass_kg"]), model=model_of(s))
                   for n, s in zip(self.names, self.sims)]
        return P.CompareStatus(active=True, ghosts=self.ghosts, designs=designs, seed=self.seed, run_index=0)

    def each(self, f) -> None:
        for s in self.sims:
            f(s)

    def step(self, k: int, sample_time: bool) -> None:
        for i, (sim, view) in enumerate(zip(self.sims, self.views)):
            r = sim.step_sample(k)[0]
            self.samples[i] = r
            if sample_time:
                c = view.col
                d = np.array([r[c["delta_att_rad_s"]], r[c["delta_alt_m"]], r[c["delta_pos_m"]]])
                self._sums[i, :3] += d * d
                self._sums[i, 3] = max(self._sums[i, 3], d[2])
        if sample_time:
            self._count += 1

    def reset(self) -> None:
        for i, sim in enumerate(self.sims):
            c = sim.scenario.control
            sim.reset()
            sim.set_setpoint(c.setpoint_position_m, c.setpoint_yaw_deg)
            self.samples[i] = self.views[i].now(sim, self.samples[i])
        self._sums[:] = 0.0
        self._count = 0

    def stats(self) -> list[P.DeltaStats]:
        n = max(self._count, 1)
        out = []
        for i, view in enumerate(self.views):
            rms = np.sqrt(self._sums[i, :3] / n)
            out.append(P.DeltaStats(samples=self._count, delta_att_rms_rad_s=float(rms[0]), delta_alt_rms_m=float(rms[1]),
                                    delta_pos_rms_m=float(rms[2]), delta_pos_max_m=float(self._sums[i, 3]),
                                    status=view.status(self.samples[i])))
        return out

    def message(self, force_W_n, paused: bool, time_scale: float, input_seq: int) -> P.CompareState:
        self.message_states = [v.state(r, wind_force_W_n=force_W_n, paused=paused, time_scale=time_scale,
                                       input_seq=input_seq, recording=False)
                               for v, r in zip(self.views, self.samples)]
        return P.CompareState(states=self.message_states, stats=self.stats())
