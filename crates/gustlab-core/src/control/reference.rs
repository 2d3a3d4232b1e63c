//! The reference the position loops track, evaluated at a time with its velocity and acceleration
//! (configured by `[reference]`, see `config::ReferenceConfig`).
//!
//! Every shape is an offset `f` from the set-point `p_sp` (so a live set-point change moves it)
//! and starts there at rest at `start_s`; τ = t − start_s. Before τ = 0 the reference is the
//! set-point with zero velocity and acceleration, as for `hover` always.
//!
//! **Circle and figure-8**: `p = p_sp + f(θ)`, `v = f'(θ)·θ̇`, `a = f''(θ)·θ̇² + f'(θ)·θ̈`,
//! jerk `j = f'''(θ)·θ̇³ + 3·f''(θ)·θ̇·θ̈ + f'(θ)·θ⃛` with
//! - circle: `f = r·(cos θ − 1, sin θ, 0)` (CCW through the set-point),
//! - figure-8 (lemniscate of Gerono): `f = (r·sin θ, (r/2)·sin 2θ, 0)`,
//!
//! and the phase θ at the lap rate ω = 2π/period_s reached smoothly over the ramp T_r:
//! `θ̇ = ω·(3u² − 2u³)`, `θ̈ = 6ω·(u − u²)/T_r`, `θ⃛ = 6ω·(1 − 2u)/T_r²`,
//! `θ = ω·T_r·(u³ − u⁴/2)` for u = τ/T_r < 1, then `θ = ω·(τ − T_r/2)`, `θ̇ = ω`, `θ̈ = θ⃛ = 0`
//! (acceleration continuous at both ends).
//!
//! **Waypoints**: legs from the set-point through each waypoint offset `w_k`; a leg of length d
//! takes `T = 1.875·d/speed` (so its peak speed is `speed_mps`) along the minimum-jerk profile
//! `s(u) = 10u³ − 15u⁴ + 6u⁵`, u = (τ − τ_k)/T: `p = w_{k−1} + (w_k − w_{k−1})·s`, `v = Δw·s'/T`,
//! `a = Δw·s''/T²`, `j = Δw·s'''/T³` (rest at every waypoint; peak acceleration 5.774·d/T²). After the last leg it
//! holds the last waypoint.
//!
//! The heading reference is the set-point's heading throughout.

use nalgebra::Rotation3;

use crate::config::{ReferenceConfig, ReferenceKind};
use crate::control::Setpoint;
use crate::math::{Mat3, Quat, Vec3};

/// The reference at one time: position, velocity, acceleration, jerk (world; m, m/s, m/s², m/s³),
/// heading.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceSample {
    pub p_W: Vec3,
    pub v_W: Vec3,
    pub a_W: Vec3,
    pub j_W: Vec3,
    /// Heading, rad, CCW from +x.
    pub yaw_rad: f64,
}

impl ReferenceSample {
    /// Hold `sp` at rest.
    #[inline(always)]
    pub fn hold(sp: &Setpoint) -> Self {
        Self {
            p_W: sp.p_W,
            v_W: Vec3::zeros(),
            a_W: Vec3::zeros(),
            j_W: Vec3::zeros(),
            yaw_rad: sp.yaw_rad,
        }
    }
}

impl ReferenceSample {
    /// The attitude that flies this sample with no disturbance (differential flatness): thrust
    /// axis b₃ along a + g·ẑ, heading ψ (b₁ in the plane of b₃ and (cos ψ, sin ψ, 0)); level at
    /// the reference heading when a + g·ẑ vanishes. The attitude tracking error is the angle
    /// between this and the body attitude.
    pub fn flat_attitude(&self, gravity_mps2: f64) -> Quat {
        let f = self.a_W + Vec3::new(0.0, 0.0, gravity_mps2);
        let b3 = if f.norm() > 1e-9 { f.normalize() } else { Vec3::z() };
        let b1c = Vec3::new(self.yaw_rad.cos(), self.yaw_rad.sin(), 0.0);
        let c = b3.cross(&b1c);
        let b2 = if c.norm() > 1e-9 { c.normalize() } else { Vec3::y() };
        let b1 = b2.cross(&b3);
        Quat::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Mat3::from_columns(&[b1, b2, b3])))
    }
}

/// Peak speed of a minimum-jerk leg per (length / duration).
pub const MIN_JERK_PEAK_SPEED: f64 = 1.875;
/// Peak acceleration of a minimum-jerk leg per (length / duration²): 10/√3.
pub const MIN_JERK_PEAK_ACCEL: f64 = 5.773_502_691_896_258;

/// One waypoint leg: offsets (from the set-point) at its ends, its start (τ) and duration, s.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Leg {
    from: Vec3,
    to: Vec3,
    start_s: f64,
    duration_s: f64,
}

/// A configured reference, ready to evaluate (built once per model).
#[derive(Clone, Debug, PartialEq)]
pub struct Reference {
    kind: ReferenceKind,
    radius_m: f64,
    omega_rad_s: f64,
    start_s: f64,
    ramp_s: f64,
    legs: Vec<Leg>,
}

impl Reference {
    pub fn new(c: &ReferenceConfig) -> Self {
        let mut legs = Vec::with_capacity(c.waypoints.len());
        let (mut from, mut t) = (Vec3::zeros(), 0.0);
        if c.kind == ReferenceKind::Waypoints {
            for w in &c.waypoints {
                let to = Vec3::from(w.offset_m);
                let duration_s = MIN_JERK_PEAK_SPEED * (to - from).norm() / c.speed_mps;
                legs.push(Leg {
                    from,
                    to,
                    start_s: t,
                    duration_s,
                });
                t += duration_s;
                from = to;
            }
        }
        Self {
            kind: c.kind,
            radius_m: c.radius_m,
            omega_rad_s: std::f64::consts::TAU / c.period_s,
            start_s: c.start_s,
            ramp_s: c.ramp_s,
            legs,
        }
    }

    /// Whether the reference is the set-point at every time (the lane path then skips it).
    #[inline(always)]
    pub fn is_hover(&self) -> bool {
        self.kind == ReferenceKind::Hover
    }

    /// The reference at time `t_s` for the set-point `sp`.
    #[inline]
    pub fn sample(&self, t_s: f64, sp: &Setpoint) -> ReferenceSample {
        let tau = t_s - self.start_s;
        if self.kind == ReferenceKind::Hover || tau.is_nan() || tau <= 0.0 {
            return ReferenceSample::hold(sp);
        }
        let (f, v, a, j) = match self.kind {
            ReferenceKind::Hover => unreachable!("returned above"),
            ReferenceKind::Circle | ReferenceKind::Lemniscate => self.lap(tau),
            ReferenceKind::Waypoints => self.waypoints(tau),
        };
        ReferenceSample {
            p_W: sp.p_W + f,
            v_W: v,
            a_W: a,
            j_W: j,
            yaw_rad: sp.yaw_rad,
        }
    }

    /// Phase θ, θ̇, θ̈, θ⃛ at τ > 0 (module docs).
    #[inline]
    fn phase(&self, tau: f64) -> (f64, f64, f64, f64) {
        let (w, tr) = (self.omega_rad_s, self.ramp_s);
        if tau < tr {
            let u = tau / tr;
            (
                w * tr * (u * u * u - 0.5 * u * u * u * u),
                w * u * u * (3.0 - 2.0 * u),
                6.0 * w * u * (1.0 - u) / tr,
                6.0 * w * (1.0 - 2.0 * u) / (tr * tr),
            )
        } else {
            (w * (tau - 0.5 * tr), w, 0.0, 0.0)
        }
    }

    /// Times at which the jerk steps (the ramp's or a leg's ends), s; for the tests.
    #[cfg(test)]
    fn jerk_steps_s(&self) -> Vec<f64> {
        let mut t = vec![self.start_s, self.start_s + self.ramp_s];
        t.extend(self.legs.iter().map(|l| self.start_s + l.start_s + l.duration_s));
        t
    }

    /// Offset, velocity, acceleration, jerk of the circle or figure-8 at τ > 0.
    #[inline]
    fn lap(&self, tau: f64) -> (Vec3, Vec3, Vec3, Vec3) {
        let (th, thd, thdd, thddd) = self.phase(tau);
        let r = self.radius_m;
        let (s, c) = th.sin_cos();
        let (f, d1, d2, d3) = if self.kind == ReferenceKind::Circle {
            (
                Vec3::new(r * (c - 1.0), r * s, 0.0),
                Vec3::new(-r * s, r * c, 0.0),
                Vec3::new(-r * c, -r * s, 0.0),
                Vec3::new(r * s, -r * c, 0.0),
            )
        } else {
            let (s2, c2) = (2.0 * th).sin_cos();
            (
                Vec3::new(r * s, 0.5 * r * s2, 0.0),
                Vec3::new(r * c, r * c2, 0.0),
                Vec3::new(-r * s, -2.0 * r * s2, 0.0),
                Vec3::new(-r * c, -4.0 * r * c2, 0.0),
            )
        };
        (
            f,
            d1 * thd,
            d2 * (thd * thd) + d1 * thdd,
            d3 * (thd * thd * thd) + d2 * (3.0 * thd * thdd) + d1 * thddd,
        )
    }

    /// Offset, velocity, acceleration, jerk along the waypoint legs at τ > 0.
    #[inline]
    fn waypoints(&self, tau: f64) -> (Vec3, Vec3, Vec3, Vec3) {
        let Some(leg) = self.legs.iter().find(|l| tau < l.start_s + l.duration_s) else {
            let last = self.legs.last().map_or(Vec3::zeros(), |l| l.to);
            return (last, Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
        };
        let t = leg.duration_s;
        let u = ((tau - leg.start_s) / t).clamp(0.0, 1.0);
        let (u2, u3) = (u * u, u * u * u);
        let s = u3 * (10.0 - 15.0 * u + 6.0 * u2);
        let s1 = 30.0 * u2 * (1.0 - u) * (1.0 - u) / t;
        let s2 = 60.0 * u * (1.0 - 3.0 * u + 2.0 * u2) / (t * t);
        let s3 = 60.0 * (1.0 - 6.0 * u + 6.0 * u2) / (t * t * t);
        let d = leg.to - leg.from;
        (leg.from + d * s, d * s1, d * s2, d * s3)
    }

    /// The largest acceleration the reference asks for, m/s², for the configuration check against
    /// what the tilt limit allows: circle and figure-8 sampled densely (2·10⁴ points) over the ramp
    /// and one lap after it (the ramp's tangential acceleration can exceed the lap's); waypoints
    /// the steepest leg's exact 5.774·d/T².
    pub fn peak_accel_mps2(&self) -> f64 {
        match self.kind {
            ReferenceKind::Hover => 0.0,
            ReferenceKind::Circle | ReferenceKind::Lemniscate => {
                let span = self.ramp_s + std::f64::consts::TAU / self.omega_rad_s;
                const N: usize = 20_000;
                (1..=N)
                    .map(|i| self.lap(span * i as f64 / N as f64).2.norm())
                    .fold(0.0, f64::max)
            }
            ReferenceKind::Waypoints => self
                .legs
                .iter()
                .filter(|l| l.duration_s > 0.0)
                .map(|l| MIN_JERK_PEAK_ACCEL * (l.to - l.from).norm() / (l.duration_s * l.duration_s))
                .fold(0.0, f64::max),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::WaypointConfig;

    fn sp() -> Setpoint {
        Setpoint {
            p_W: Vec3::new(1.0, -2.0, 15.0),
            yaw_rad: 0.3,
        }
    }

    fn cfg(kind: ReferenceKind) -> ReferenceConfig {
        ReferenceConfig {
            kind,
            start_s: 1.0,
            waypoints: vec![
                WaypointConfig {
                    offset_m: [4.0, 0.0, 0.0],
                },
                WaypointConfig {
                    offset_m: [4.0, 3.0, 1.0],
                },
            ],
            ..ReferenceConfig::default()
        }
    }

    /// Velocity, acceleration and jerk are the time derivatives of position, velocity and
    /// acceleration (central
    /// differences, h = 1e-5 s), across the ramp, the legs and their joins.
    #[test]
    fn derivatives_match_finite_differences() {
        for kind in [
            ReferenceKind::Circle,
            ReferenceKind::Lemniscate,
            ReferenceKind::Waypoints,
        ] {
            let r = Reference::new(&cfg(kind));
            let h = 1e-5;
            for i in 0..4000 {
                let t = 0.9 + i as f64 * 0.0037;
                let (a, b, c) = (r.sample(t - h, &sp()), r.sample(t, &sp()), r.sample(t + h, &sp()));
                let v_fd = (c.p_W - a.p_W) / (2.0 * h);
                let a_fd = (c.v_W - a.v_W) / (2.0 * h);
                assert!(
                    (v_fd - b.v_W).norm() < 1e-6,
                    "{kind:?} t={t}: v {:?} vs {:?}",
                    b.v_W,
                    v_fd
                );
                assert!(
                    (a_fd - b.a_W).norm() < 1e-4,
                    "{kind:?} t={t}: a {:?} vs {:?}",
                    b.a_W,
                    a_fd
                );
                // The jerk steps where the ramp or a leg begins or ends.
                let j_fd = (c.a_W - a.a_W) / (2.0 * h);
                let at_step = r.jerk_steps_s().iter().any(|k| (t - k).abs() < 2.0 * h);
                assert!(
                    at_step || (j_fd - b.j_W).norm() < 1e-3,
                    "{kind:?} t={t}: j {:?} vs {:?}",
                    b.j_W,
                    j_fd
                );
                assert_eq!(b.yaw_rad, 0.3);
            }
        }
    }

    #[test]
    fn every_shape_starts_at_the_setpoint_at_rest_and_follows_its_geometry() {
        for kind in [
            ReferenceKind::Hover,
            ReferenceKind::Circle,
            ReferenceKind::Lemniscate,
            ReferenceKind::Waypoints,
        ] {
            let r = Reference::new(&cfg(kind));
            for t in [0.0, 0.5, 1.0] {
                assert_eq!(r.sample(t, &sp()), ReferenceSample::hold(&sp()), "{kind:?} at {t}");
            }
        }
        // Circle: every point at distance r from the centre (set-point − r·x̂), after the ramp at
        // speed r·ω and centripetal acceleration r·ω².
        let r = Reference::new(&cfg(ReferenceKind::Circle));
        let centre = sp().p_W - Vec3::new(2.0, 0.0, 0.0);
        let w = std::f64::consts::TAU / 10.0;
        for i in 0..100 {
            let s = r.sample(1.0 + i as f64 * 0.3, &sp());
            assert!(((s.p_W - centre).norm() - 2.0).abs() < 1e-12);
            if i as f64 * 0.3 > 2.0 {
                assert!((s.v_W.norm() - 2.0 * w).abs() < 1e-12);
                assert!((s.a_W.norm() - 2.0 * w * w).abs() < 1e-12);
            }
        }
        // Figure-8 (offsets): y = x·cos θ, so on Gerono's curve r²·y² = x²·(r² − x²).
        let r8 = Reference::new(&cfg(ReferenceKind::Lemniscate));
        for i in 0..200 {
            let s = r8.sample(1.0 + i as f64 * 0.11, &sp());
            let (x, y) = (s.p_W.x - sp().p_W.x, s.p_W.y - sp().p_W.y);
            assert!((4.0 * y * y - x * x * (4.0 - x * x)).abs() < 1e-9, "{x} {y}");
        }
        // After the ramp (θ = ω(τ − T_r/2)): a whole lap later the same point.
        let (a, b) = (r8.sample(5.0, &sp()), r8.sample(15.0, &sp()));
        assert!((a.p_W - b.p_W).norm() < 1e-9);
        // Waypoints: through each waypoint at rest, peak speed = the limit, then hold the last.
        let rw = Reference::new(&cfg(ReferenceKind::Waypoints));
        let t1 = 1.0 + 1.875 * 4.0 / 2.0;
        let at1 = rw.sample(t1, &sp());
        assert!((at1.p_W - (sp().p_W + Vec3::new(4.0, 0.0, 0.0))).norm() < 1e-12);
        assert!(at1.v_W.norm() < 1e-12);
        let mid = rw.sample(1.0 + 0.5 * 1.875 * 4.0 / 2.0, &sp());
        assert!((mid.v_W.norm() - 2.0).abs() < 1e-12, "{}", mid.v_W.norm());
        let end = rw.sample(100.0, &sp());
        assert_eq!(end.p_W, sp().p_W + Vec3::new(4.0, 3.0, 1.0));
        assert_eq!((end.v_W, end.a_W), (Vec3::zeros(), Vec3::zeros()));
    }

    #[test]
    fn peak_acceleration_bounds_every_sample() {
        for kind in [
            ReferenceKind::Circle,
            ReferenceKind::Lemniscate,
            ReferenceKind::Waypoints,
        ] {
            let r = Reference::new(&cfg(kind));
            let peak = r.peak_accel_mps2();
            let seen = (0..20000)
                .map(|i| r.sample(1.0 + i as f64 * 0.001, &sp()).a_W.norm())
                .fold(0.0, f64::max);
            assert!(seen <= peak * (1.0 + 1e-4), "{kind:?}: {seen} > {peak}");
            assert!(seen >= 0.99 * peak, "{kind:?}: {seen} ≪ {peak}");
        }
    }
}
