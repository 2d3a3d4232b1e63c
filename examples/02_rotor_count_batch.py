"""Thesis §7.3 in miniature: 3..8 rotors, physical fidelity, 20 seeds each, δ_pos medians."""

import numpy as np

import gustlab

base = gustlab.load_preset("thesis-quad").with_overrides(
    ['fidelity="physical"', 'control.controller="pid"', "control.rate_hz=500"])
for rotors in range(3, 9):
    scenario = base.with_overrides([f"airframe.rotors={rotors}", f"airframe.yaw_servo.enabled={str(rotors == 3).lower()}"])
    sim = gustlab.Simulator(scenario, n=20, seed=1)
    result = sim.run(30.0, measure_start_s=10.0)
    per_run = result.per_run()
    print(f"n = {rotors}: δ_pos median over runs {np.median(per_run['delta_pos_m_median']):.3f} m, "
          f"crashed {int(per_run['crashed'].sum())}")
