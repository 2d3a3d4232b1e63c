"""Fly the thesis quadrotor for 30 s in the Table 1 wind and print its stability summary."""

import gustlab

sim = gustlab.Simulator(gustlab.load_preset("thesis-quad"), seed=1)
result = sim.run(30.0)
for name, stats in result.summary["measures"].items():
    print(f"{name:16s} median {stats['median']:.4f}  p95 {stats['p95']:.4f}  max {stats['max']:.4f}")
