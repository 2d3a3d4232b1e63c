"""gustlab against peer simulators: single-vehicle hover and batches, interleaved, medians.

    bash benchmarks/peers/run.sh            (sets up the environments, then runs this)
    benchmarks/peers/.venv/bin/python benchmarks/peers/bench_peers.py [--reps 5] [--quick]

Every timed run is its own process (``worker.py``), in the peer's environment: `.venv` for
gustlab, RotorPy and PyFlyt, `.venv-cf` for crazyflow. Within a comparison group the runs are
interleaved A B C A B C … for ``--reps`` repetitions, and medians are reported. Raw results go to
benchmarks/peers/.raw/ (gitignored); the table to benchmarks/results/peers.md.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import time
from datetime import datetime
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
OUT = ROOT / "benchmarks" / "results" / "peers.md"
RAW = HERE / ".raw"
PY = {"main": str(HERE / ".venv" / "bin" / "python"), "cf": str(HERE / ".venv-cf" / "bin" / "python")}
VENV = {"gustlab": "main", "rotorpy": "main", "rotorpy-batched": "main", "pyflyt": "main", "crazyflow": "cf",
        "gustlab-env": "main", "pyflyt-env": "main", "crazyflow-env": "cf"}
ENV_GROUP = "Gymnasium environments, hover (vehicle-steps/s = env-steps/s)"

BATCH_N = (1, 100, 1000, 10000)


def gl(key: str, n: int, budget: float, dt: float, integrator: str, controller: str, label: str, rate: float | None = None,
       threads: int = 0):
    """gustlab config; ``budget`` = vehicle-steps per timed run."""
    steps = max(int(budget / n), 50)
    kw = {"n": n, "seconds": round(steps * dt, 9), "dt_s": dt, "integrator": integrator, "controller": controller}
    if rate is not None:
        kw["rate_hz"] = rate
    if threads:
        kw["threads"] = threads
    return {"key": key, "sim": "gustlab", "kw": kw, "label": label}


def single_groups(quick: bool) -> list[dict]:
    b = 2e5 if quick else 2e6
    return [
        {"name": "RotorPy, one vehicle (dt 10 ms)", "runs": [
            {"key": "rotorpy-1", "sim": "rotorpy", "kw": {"seconds": 2.0 if quick else 5.0},
             "label": "Multirotor + SE3Control, per-step Python loop"},
            gl("gl-rk4-1ms", 1, b, 0.001, "rk4", "pid", "1 kHz RK4, pid @ 500 Hz, one step(n) call"),
            gl("gl-si-10ms", 1, b / 4, 0.01, "semi_implicit", "pid", "semi_implicit at RotorPy's dt, pid @ 100 Hz"),
        ]},
        {"name": "PyFlyt, one vehicle (dt 1/240 s)", "runs": [
            {"key": "pyflyt-1", "sim": "pyflyt", "kw": {"n": 1, "seconds": 3.0 if quick else 10.0},
             "label": "Aviary quadx, mode 7 position hold @ 120 Hz"},
            gl("gl-rk4-1ms", 1, b, 0.001, "rk4", "pid", "1 kHz RK4, pid @ 500 Hz"),
            gl("gl-si-240", 1, b / 2, 1 / 240, "semi_implicit", "pid", "semi_implicit at PyFlyt's dt, pid @ 240 Hz", 240.0),
        ]},
        {"name": "crazyflow, one vehicle (dt 2 ms)", "runs": [
            {"key": "cf-att-1", "sim": "crazyflow", "kw": {"n": 1, "seconds": 20.0 if not quick else 4.0, "mode": "attitude"},
             "label": "attitude control (default), fused step(n)"},
            {"key": "cf-rv-1", "sim": "crazyflow", "kw": {"n": 1, "seconds": 40.0 if not quick else 4.0, "mode": "rotor_vel"},
             "label": "uncontrolled (rotor_vel held), fused step(n)"},
            {"key": "cf-att-1-loop", "sim": "crazyflow", "kw": {"n": 1, "seconds": 2.0, "mode": "attitude", "fused": False},
             "label": "attitude control, step(1) per call"},
            gl("gl-rk4-1ms", 1, b, 0.001, "rk4", "pid", "1 kHz RK4, pid @ 500 Hz"),
            gl("gl-si-2ms-pid", 1, b, 0.002, "semi_implicit", "pid", "semi_implicit at crazyflow's dt, pid @ 500 Hz"),
            gl("gl-si-2ms-ol", 1, b, 0.002, "semi_implicit", "open-loop", "semi_implicit at crazyflow's dt, open loop (rotors held)"),
        ]},
    ]


def batch_groups(quick: bool) -> list[dict]:
    ns = (1, 100, 1000) if quick else BATCH_N
    groups = []
    for n in ns:
        b = (2e5 if quick else 3e6) if n > 1 else (2e5 if quick else 2e6)
        rp_steps = {1: 100, 100: 100, 1000: 50, 10000: 30}[n]
        cf_steps = max(int((2e5 if quick else 4e6) / n), 100)
        runs = [
            {"key": f"rpb-{n}", "sim": "rotorpy-batched", "kw": {"n": n, "seconds": round(rp_steps * 0.01, 6) if not quick else 0.2},
             "label": "BatchedMultirotor rk4 + BatchedSE3Control (torch CPU, default threads = 2)"},
            {"key": f"rpb1t-{n}", "sim": "rotorpy-batched",
             "kw": {"n": n, "threads": 1, "seconds": round(rp_steps * 0.01, 6) if not quick else 0.2},
             "label": "same, torch.set_num_threads(1)"},
            {"key": f"cf-att-{n}", "sim": "crazyflow", "kw": {"n": n, "seconds": cf_steps * 0.002, "mode": "attitude"},
             "label": "n_worlds = N, attitude control, fused step(n)"},
            {"key": f"cf-rv-{n}", "sim": "crazyflow", "kw": {"n": n, "seconds": cf_steps * 0.002, "mode": "rotor_vel"},
             "label": "n_worlds = N, uncontrolled (rotor_vel), fused step(n)"},
            gl(f"gl-rk4-1ms-{n}", n, b, 0.001, "rk4", "pid", "1 kHz RK4, pid @ 500 Hz"),
            gl(f"gl-si-10ms-{n}", n, b, 0.01, "semi_implicit", "pid", "semi_implicit at RotorPy's dt, pid @ 100 Hz"),
            gl(f"gl-si-2ms-pid-{n}", n, b, 0.002, "semi_implicit", "pid", "semi_implicit at crazyflow's dt, pid @ 500 Hz"),
            gl(f"gl-si-2ms-ol-{n}", n, b, 0.002, "semi_implicit", "open-loop", "semi_implicit at crazyflow's dt, open loop"),
        ]
        if n == 10000:  # what limits gustlab here: cost per vehicle-step on one core, and the scaling to 2
            runs += [gl("gl-rk4-1ms-10000-t1", n, b / 2, 0.001, "rk4", "pid", "1 kHz RK4, pid @ 500 Hz, threads = 1", threads=1),
                     gl("gl-si-2ms-ol-10000-t1", n, b / 2, 0.002, "semi_implicit", "open-loop",
                        "semi_implicit at crazyflow's dt, open loop, threads = 1", threads=1)]
        if n == 100:
            runs.insert(3, {"key": "pyflyt-100", "sim": "pyflyt", "kw": {"n": 100, "seconds": 1.0 if quick else 2.0},
                            "label": "100 quadx in one Aviary (no batching), mode 7"})
        groups.append({"name": f"batch N = {n}", "runs": runs})
    return groups


def env_groups(quick: bool) -> list[dict]:
    """gustlab's Gymnasium envs against the peers' on a hover task (issue 17: the vector env at
    N = 4,096 ≥ 20× the faster peer env)."""
    n, vsteps, ssteps = (256, 20, 500) if quick else (4096, 100, 5000)
    return [{"name": ENV_GROUP, "runs": [
        {"key": f"gl-env-{n}", "sim": "gustlab-env", "kw": {"n": n, "steps": vsteps},
         "label": f"native vector env, N = {n}, one engine call per step"},
        {"key": "gl-env-1", "sim": "gustlab-env", "kw": {"n": 1, "steps": ssteps}, "label": "one env, gym.make"},
        {"key": "pyflyt-env-1", "sim": "pyflyt-env", "kw": {"steps": ssteps // 5}, "label": "PyFlyt QuadX hover, one env"},
        {"key": f"cf-env-{n}", "sim": "crazyflow-env", "kw": {"n": n, "steps": vsteps},
         "label": f"crazyflow vector env, N = {n}"},
    ]}]


def run_one(run: dict) -> dict:
    py = PY[VENV[run["sim"]]]
    load0 = os.getloadavg()
    t0 = time.perf_counter()
    p = subprocess.run([py, str(HERE / "worker.py"), run["sim"], json.dumps(run["kw"])],
                       capture_output=True, text=True, timeout=1800, cwd=RAW)  # MuJoCo drops a log in the cwd
    proc_s = time.perf_counter() - t0
    load1 = os.getloadavg()
    if p.returncode != 0:
        tail = (p.stderr or p.stdout).strip().splitlines()[-1:] or ["?"]
        return {"error": tail[0][:300], "load_before": load0, "load_after": load1}
    res = json.loads(p.stdout.strip().splitlines()[-1])
    res.update({"load_before": load0, "load_after": load1, "process_s": proc_s})
    return res


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--quick", action="store_true", help="short runs, 1 rep, N ≤ 1000: for debugging the harness")
    ap.add_argument("--only", default="", help="comma-separated group name substrings")
    ap.add_argument("--out", default=str(OUT))
    ap.add_argument("--table-from", default="", help="rewrite the table from a saved .raw/*.json without running")
    args = ap.parse_args()
    reps = 1 if args.quick else args.reps
    groups = single_groups(args.quick) + batch_groups(args.quick) + env_groups(args.quick)
    if args.only:
        groups = [g for g in groups if any(s in g["name"] for s in args.only.split(","))]
    if args.table_from:
        saved = json.loads(Path(args.table_from).read_text())
        names = {g["name"]: g for g in saved["groups"]}
        groups = [dict(g, **names[g["name"]]) for g in single_groups(False) + batch_groups(False) + env_groups(False)
                  if g["name"] in names]
        reps = 1 + max(r["rep"] for r in saved["results"])
        started = Path(args.table_from).stem.removeprefix("peers-")
        write_table(groups, saved["results"], reps, started, Path(args.out), False)
        return 0
    RAW.mkdir(exist_ok=True)
    started = datetime.now().isoformat(timespec="seconds")
    results: list[dict] = []
    for g in groups:
        g["load_start"] = os.getloadavg()
        for r in range(reps):
            for run in g["runs"]:  # interleaved: A B C … then again
                res = run_one(run)
                res.update({"group": g["name"], "key": run["key"], "rep": r, "label": run["label"]})
                results.append(res)
                vs = (res["n"] * res["steps"] / res["wall_s"]) if "error" not in res else float("nan")
                print(f"[{g['name']}] rep {r} {run['key']}: "
                      + (f"{vs:.4g} vehicle-steps/s, load {res['load_before'][0]:.2f}" if "error" not in res else res["error"]),
                      flush=True)
        g["load_end"] = os.getloadavg()
    (RAW / f"peers-{started}.json").write_text(json.dumps({"groups": [{k: v for k, v in g.items() if k != "runs"} for g in groups],
                                                           "results": results}, indent=1))
    write_table(groups, results, reps, started, Path(args.out), args.quick)
    return 0


# -- table --------------------------------------------------------------------------------------
def med(xs):
    xs = [x for x in xs if x == x]
    return statistics.median(xs) if xs else float("nan")


def fmt(x: float) -> str:
    if x != x:
        return "—"
    if x >= 1e4:
        m, e = f"{x:.2e}".split("e")
        return f"{m}×10^{int(e)}"
    return f"{x:.3g}"


def summarise(results: list[dict], group: str, key: str) -> dict | None:
    rs = [r for r in results if r["group"] == group and r["key"] == key]
    ok = [r for r in rs if "error" not in r]
    if not ok:
        return {"error": rs[0]["error"] if rs else "not run"}
    s0 = ok[0]
    return {
        **{k: s0[k] for k in ("sim", "version", "n", "dt_s", "integrator", "controller", "label")},
        "vsps": med([r["n"] * r["steps"] / r["wall_s"] for r in ok]),
        "sps": med([r["steps"] / r["wall_s"] for r in ok]),
        "rtf": med([r["sim_time_s"] / r["wall_s"] for r in ok]),
        "startup": med([r["startup_s"] for r in ok]),
        "compile": med([r["compile_s"] for r in ok]),
        "spread": (min(r["n"] * r["steps"] / r["wall_s"] for r in ok), max(r["n"] * r["steps"] / r["wall_s"] for r in ok)),
        "load": (min(r["load_before"][0] for r in ok), max(r["load_before"][0] for r in ok)),
        "reps": len(ok),
        "hover_error_m": max(r["hover_error_m"] for r in ok),
        "all_ok": all(r["ok"] for r in ok),
        "threads": s0.get("threads", 0),
    }


# which gustlab row is the like-for-like partner of each peer row
PARTNER = {
    "rotorpy-1": "gl-si-10ms", "pyflyt-1": "gl-si-240", "cf-att-1": "gl-si-2ms-pid", "cf-rv-1": "gl-si-2ms-ol",
    "cf-att-1-loop": "gl-si-2ms-pid",
}


def partner(key: str, group: str = "") -> tuple[str, str]:
    """(RK4 1 kHz partner, like-for-like partner) keys for a peer row."""
    if group == ENV_GROUP:  # the peer env against gustlab's vector env and its one env
        vec = next((f"gl-env-{k.rsplit('-', 1)[1]}" for k in [key] if key.startswith("cf-env-")), "gl-env-4096")
        return vec, "gl-env-1"
    if key in PARTNER and not group.startswith("batch"):
        return "gl-rk4-1ms", PARTNER[key]
    n = key.rsplit("-", 1)[-1]
    if key.startswith("rpb"):
        return f"gl-rk4-1ms-{n}", f"gl-si-10ms-{n}"
    if key.startswith("cf-att-"):
        return f"gl-rk4-1ms-{n}", f"gl-si-2ms-pid-{n}"
    if key.startswith("cf-rv-"):
        return f"gl-rk4-1ms-{n}", f"gl-si-2ms-ol-{n}"
    if key.startswith("pyflyt-"):
        return f"gl-rk4-1ms-{n}", f"gl-si-2ms-pid-{n}"  # no 1/240 batch row; nearest
    return "", ""


def write_table(groups, results, reps, started, out: Path, quick: bool) -> None:
    try:
        gpd = (HERE / ".install-gym-pybullet-drones.log").read_text().strip().splitlines()
        gpd_err = next((line for line in gpd if line.startswith("ERROR")), gpd[-1] if gpd else "not tried")
    except FileNotFoundError:
        gpd_err = "not tried (run setup_envs.sh)"
    cpu = "?"
    try:
        cpu = next(line.split(":", 1)[1].strip() for line in open("/proc/cpuinfo") if line.startswith("model name"))
    except Exception:
        pass
    L = [
        "# gustlab vs peer simulators",
        "",
        f"Generated by `bash benchmarks/peers/run.sh` (`bench_peers.py{' --quick' if quick else ''}`), started {started}; "
        f"{cpu}, {os.cpu_count()} cores, Linux, Python {platform.python_version()}. "
        f"Medians of {reps} interleaved repetitions (A B C … A B C …), each run a fresh process; "
        "steps/s = physics steps per wall-clock second of the timed loop only (start-up and JIT compile "
        "excluded, reported separately); vehicle-steps/s = N × steps/s; RTF = simulated s / wall s. "
        "Load = 1-min load average (`os.getloadavg`, what `uptime` prints) just before the runs of that row "
        "(min–max over repetitions); another CPU benchmark shared the machine for part of the session, "
        "so a load above ~2 on these 2 cores means the numbers are pessimistic.",
        "",
        "Work: hover at 1 m, no wind, starting at the set-point with rotors at hover speed, each "
        "simulator's own default controller and time step. gustlab: `crazyflie` preset (27 g), wind off, "
        "ground off; its timed call is one `Simulator.step(steps)` (all cores). Peers: RotorPy's Crazyflie "
        "(`SE3Control`, RK45 via scipy each step; batched: torch `BatchedMultirotor` rk4 + `BatchedSE3Control`), "
        "PyFlyt `quadx` (mode 7, motor noise ratio 0), crazyflow `cf21B_500` (first-principles dynamics, Euler).",
        "",
        "| group | simulator | version | mode | N | dt (s) | integrator | controller | steps/s | vehicle-steps/s | RTF | start-up s | compile s | load | gustlab RK4 1 ms / peer | gustlab like-for-like / peer |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for g in groups:
        for run in g["runs"]:
            s = summarise(results, g["name"], run["key"])
            if s is None:
                continue
            if "error" in s:
                L.append(f"| {g['name']} | {run['sim']} | | {run['label']} | | | | | failed: {s['error']} | | | | | | | |")
                continue
            r1 = r2 = ""
            if s["sim"] != "gustlab":
                k1, k2 = partner(run["key"], g["name"])
                g1, g2 = summarise(results, g["name"], k1), summarise(results, g["name"], k2)
                if g1 and "error" not in g1:
                    r1 = f"{g1['vsps'] / s['vsps']:.3g}×"
                if g2 and "error" not in g2:
                    r2 = f"{g2['vsps'] / s['vsps']:.3g}× (vs {g2['integrator']}, {g2['dt_s']:.4g} s, {g2['controller']})"
            hov = "" if s["all_ok"] else f" ⚠ hover error {s['hover_error_m']:.2g} m"
            L.append(
                f"| {g['name']} | {s['sim']} | {s['version']} | {s['label']}{hov} | {s['n']} | {s['dt_s']:.4g} | {s['integrator']} | "
                f"{s['controller']}{' (1 thread)' if s.get('threads') == 1 else ''} | {fmt(s['sps'])} | {fmt(s['vsps'])} | {fmt(s['rtf'])} | {s['startup']:.3g} | {s['compile']:.3g} | "
                f"{s['load'][0]:.2f}–{s['load'][1]:.2f} | {r1} | {r2} |")
    L += [
        f"| — | gym-pybullet-drones | — | not installed: `pip install gym-pybullet-drones` → {gpd_err} | | | | | | | | | | | | |",
        "",
        "Load average per group (start → end): "
        + "; ".join(f"{g['name']}: {g['load_start'][0]:.2f} → {g.get('load_end', g['load_start'])[0]:.2f}" for g in groups)
        + ".",
    ]
    L += ["", *targets(results), "", *limits(results)]
    out.write_text("\n".join(L) + "\n")
    print(out.read_text())


def limits(results: list[dict]) -> list[str]:
    """What bounds gustlab at N = 10,000, from the 1-thread rows."""
    g = "batch N = 10000"

    def v(key):
        x = summarise(results, g, key)
        return None if x is None or "error" in x else x["vsps"]

    rk1, rk2, si1, si2 = v("gl-rk4-1ms-10000-t1"), v("gl-rk4-1ms-10000"), v("gl-si-2ms-ol-10000-t1"), v("gl-si-2ms-ol-10000")
    cfr, cfa, rpb = v("cf-rv-10000"), v("cf-att-10000"), max(filter(None, [v("rpb-10000"), v("rpb1t-10000")]), default=None)
    if not all([rk1, rk2, si1, si2, cfr]):
        return []
    cores = os.cpu_count() or 1
    best_cf = max(filter(None, [cfr, cfa]))
    out = [
        "## What limits gustlab at 10,000 vehicles",
        "",
        f"gustlab's batch throughput is its cost per vehicle-step on one core times the cores. Measured here: "
        f"RK4 at 1 ms with `pid` at 500 Hz costs {1e9 / rk1:.0f} ns per vehicle-step on one thread and "
        f"{cores * 1e9 / rk2:.0f} core-ns with {cores} threads (scaling ×{rk2 / rk1:.2f}); semi_implicit open loop at "
        f"2 ms costs {1e9 / si1:.0f} ns on one thread, ×{si2 / si1:.2f} with {cores}. "
        f"crazyflow's fastest mode at N = 10,000 spends {cores * 1e9 / best_cf:.0f} core-ns per vehicle-step; "
        f"5× that would need gustlab at ≤ {cores * 1e9 / best_cf / 5:.0f} core-ns.",
        "",
        "- gustlab integrates each vehicle in float64 with its whole state (rotor lag, per-vehicle "
        "controller, wind/status checks). Its lane kernel runs 4 vehicles per AVX2 instruction (4 × f64) for "
        "the integrator (RK4 or semi_implicit), the `pid` controller and the mixer; per vehicle remain the "
        "wind, open-loop command handling and the copies into and out of the lanes, which dominate the "
        "open-loop semi_implicit rows (one derivative per step, no controller).",
        "- crazyflow compiles one XLA program over the whole batch in float32; on this CPU (AVX-512) that is up "
        "to 16 vehicles per instruction, and its uncontrolled rollout has no controller at all. Per vehicle it "
        "does less work in narrower numbers; gustlab's advantage at N = 1 (no dispatch, no JIT, no device "
        "round-trips) shrinks once the batch amortises XLA's per-call overhead.",
        "- Two cores in a VM whose speed moves by about ±10 % from minute to minute; the load column says how "
        "busy the machine was before each row.",
    ]
    if rpb:
        out.append(f"- Against RotorPy batched ({rpb:.3g} vehicle-steps/s), 50× needs {50 * rpb:.3g} vehicle-steps/s.")
    return out


def targets(results: list[dict]) -> list[str]:
    """The issue's targets, judged on the medians above (both gustlab rows)."""
    def v(group, key):
        x = summarise(results, group, key)
        return None if x is None or "error" in x else x["vsps"]

    G1 = {"RotorPy": "RotorPy, one vehicle (dt 10 ms)", "PyFlyt": "PyFlyt, one vehicle (dt 1/240 s)",
          "crazyflow": "crazyflow, one vehicle (dt 2 ms)"}
    rows = []

    def row(name, need, gl_rk4, gl_lfl, peer, peer_desc):
        if peer is None or (gl_rk4 is None and gl_lfl is None):
            rows.append(f"| {name} | ≥ {need:g}× | not measured | | |")
            return
        r1 = gl_rk4 / peer if gl_rk4 else float("nan")
        r2 = gl_lfl / peer if gl_lfl else float("nan")
        met = "met" if max(r1, r2) >= need else "not met"
        both = " (both rows)" if min(r1, r2) >= need else (" (like-for-like row only)" if r2 >= need > r1 else "")
        rows.append(f"| {name} | ≥ {need:g}× | {r1:.3g}× | {r2:.3g}× | **{met}**{both if met == 'met' else ''}; peer row: {peer_desc} |")

    g = G1["RotorPy"]
    row("one vehicle vs RotorPy", 100, v(g, "gl-rk4-1ms"), v(g, "gl-si-10ms"), v(g, "rotorpy-1"), "Multirotor + SE3Control")
    g = G1["PyFlyt"]
    row("one vehicle vs PyFlyt", 100, v(g, "gl-rk4-1ms"), v(g, "gl-si-240"), v(g, "pyflyt-1"), "Aviary quadx mode 7")
    g = G1["crazyflow"]
    cands = [(v(g, k), k) for k in ("cf-att-1", "cf-rv-1")]
    cands = [c for c in cands if c[0] is not None]
    if cands:
        best, k = max(cands)
        row("one vehicle vs crazyflow's fastest CPU mode", 2.5, v(g, "gl-rk4-1ms"), v(g, PARTNER[k]), best,
            f"{k} (fused step(n)), vs gustlab {PARTNER[k]}")
    g = "batch N = 10000"
    cands = [(v(g, k), k) for k in ("cf-att-10000", "cf-rv-10000")]
    cands = [c for c in cands if c[0] is not None]
    if cands:
        best, k = max(cands)
        _, lfl = partner(k, g)
        row("10,000 vehicles vs crazyflow (fastest mode)", 5, v(g, "gl-rk4-1ms-10000"), v(g, lfl), best, f"{k}, vs gustlab {lfl}")
    cands = [(v(g, k), k) for k in ("rpb-10000", "rpb1t-10000")]
    cands = [c for c in cands if c[0] is not None]
    if cands:
        best, k = max(cands)
        row("10,000 vehicles vs RotorPy batched (faster thread setting)", 50, v(g, "gl-rk4-1ms-10000"),
            v(g, "gl-si-10ms-10000"), best, k)
    g = ENV_GROUP
    cands = [(v(g, k), k) for k in ("pyflyt-env-1", "cf-env-4096")]
    cands = [c for c in cands if c[0] is not None]
    if cands:
        best, k = max(cands)
        row("Gymnasium vector env N = 4,096 vs the faster peer env", 20, v(g, "gl-env-4096"), v(g, "gl-env-1"), best,
            f"{k} (env-steps/s; second column: gustlab's one env)")
    return ["## Targets (ratios of the medians above)", "",
            "| target | needed | gustlab RK4 1 ms, pid / peer | gustlab like-for-like / peer | verdict |",
            "|---|---|---|---|---|", *rows]


if __name__ == "__main__":
    raise SystemExit(main())
