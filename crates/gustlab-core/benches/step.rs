//! Criterion benchmarks of the engine's hot path on the benchmark scenario
//! (`benches/scenario/mod.rs`: physical quad, RK4 at 1 ms, `pid` at 500 Hz, Dryden + thesis wind,
//! hovering at 15 m).
//!
//! * `single/*`: one vehicle, `Batch::step(1000)` per iteration; throughput = physics steps.
//!   Variants separate the integrator (RK4 vs semi-implicit), the wind components and the controller.
//! * `batch/N`: N = 100, 1 000, 10 000 vehicles on every core; throughput = vehicle-steps.
//! * `parts/*`: one wind advance and one controller period alone (the cost of each piece).
//!
//! `cargo bench -p gustlab-core --bench step` (add `-- single` etc. to filter). Results are
//! recorded in `benchmarks/results/core.md`.

#[path = "scenario/mod.rs"]
mod scenario;

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use gustlab_core::batch::Batch;
use gustlab_core::config::{ControllerKind, Integrator, SimConfig};
use gustlab_core::control;
use gustlab_core::model::VehicleModel;
use gustlab_core::vehicle;
use scenario::Wind;

const SEED: u64 = 7;

fn single(c: &mut Criterion) {
    const STEPS: u64 = 1000;
    let mut g = c.benchmark_group("single");
    g.throughput(Throughput::Elements(STEPS));
    g.measurement_time(Duration::from_secs(3));
    let variants: [(&str, SimConfig); 7] = [
        ("rk4_full", scenario::config()),
        (
            "semi_implicit_full",
            scenario::config_with(Integrator::SemiImplicit, Wind::Both, ControllerKind::Pid),
        ),
        (
            "rk4_no_wind",
            scenario::config_with(Integrator::Rk4, Wind::None, ControllerKind::Pid),
        ),
        (
            "rk4_dryden_only",
            scenario::config_with(Integrator::Rk4, Wind::Dryden, ControllerKind::Pid),
        ),
        (
            "rk4_thesis_wind_only",
            scenario::config_with(Integrator::Rk4, Wind::Thesis, ControllerKind::Pid),
        ),
        (
            "rk4_thesis_pid",
            scenario::config_with(Integrator::Rk4, Wind::Both, ControllerKind::ThesisPid),
        ),
        // Open loop at the initial hover commands: the bare dynamics + integrator.
        (
            "rk4_no_wind_open_loop",
            scenario::config_with(Integrator::Rk4, Wind::None, ControllerKind::OpenLoop),
        ),
    ];
    for (name, cfg) in variants.iter() {
        let mut b = Batch::new(cfg, 1, SEED, 0, 1).expect("valid scenario");
        g.bench_function(*name, |bench| bench.iter(|| b.step(black_box(STEPS))));
    }
    g.finish();
}

fn batch(c: &mut Criterion) {
    let mut g = c.benchmark_group("batch");
    g.sample_size(10);
    g.measurement_time(Duration::from_secs(4));
    let cfg = scenario::config();
    for &(n, steps) in &[(100usize, 200u64), (1_000, 20), (10_000, 5)] {
        let mut b = Batch::new(&cfg, n, SEED, 0, 0).expect("valid scenario");
        g.throughput(Throughput::Elements(n as u64 * steps));
        g.bench_with_input(BenchmarkId::from_parameter(n), &steps, |bench, &steps| {
            bench.iter(|| b.step(black_box(steps)))
        });
    }
    // The same batch of 10 000 with the per-vehicle (scalar) kernel, for comparison with the lanes.
    let (n, steps) = (10_000usize, 5u64);
    let mut b = Batch::new(&cfg, n, SEED, 0, 0).expect("valid scenario");
    b.set_kernel(gustlab_core::lanes::Kernel::Scalar);
    g.throughput(Throughput::Elements(n as u64 * steps));
    g.bench_with_input(BenchmarkId::new("scalar_kernel", n), &steps, |bench, &steps| {
        bench.iter(|| b.step(black_box(steps)))
    });
    g.finish();
}

fn parts(c: &mut Criterion) {
    let mut g = c.benchmark_group("parts");
    g.measurement_time(Duration::from_secs(2));
    let m = VehicleModel::new(&scenario::config()).expect("valid scenario");
    let dt = m.dt_s();

    // One wind advance (Dryden + thesis), stepping time like the engine does.
    let mut st = vehicle::initial_state(&m, SEED, 0);
    let mut k = 0u64;
    g.bench_function("wind_advance", |bench| {
        bench.iter(|| {
            k += 1;
            black_box(m.wind.advance(
                &mut st.wind,
                k as f64 * dt,
                dt,
                black_box(&st.body.p_W),
                black_box(&st.body.v_W),
            ))
        })
    });

    // One `pid` control period plus the mixer (what runs every second physics step).
    let mut st = vehicle::initial_state(&m, SEED, 0);
    g.bench_function("pid_control_and_mix", |bench| {
        bench.iter(|| {
            let obs = vehicle::observe(&m, black_box(&st));
            let cmd = control::control(
                &m.cfg.control,
                &m.plant,
                &mut st.controller,
                &obs,
                &st.inputs.setpoint,
                &st.inputs.manual,
            );
            vehicle::apply_command(&m, &mut st, cmd);
            black_box(st.rotor_cmd_rad_s[0])
        })
    });
    g.finish();
}

criterion_group!(benches, single, batch, parts);
criterion_main!(benches);
