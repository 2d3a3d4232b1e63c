//! What a lane group holds between steps and the group's wind: the bodies held in lanes
//! ([`HeldBodies`], [`MotionLanes`]), the held Dryden turbulence's write-back, and the group's
//! wind samples when it is not held (`exec::lanes`'s group loop uses them).

use crate::exec::lanes::{BodyLanes, Kernel};
use crate::math::Vec3;
use crate::model::VehicleModel;
use crate::physics::state::VehicleState;
use crate::simd::real::{Real, F4, LANES};
use crate::wind::WindSample;

/// Write a group's held wind back into its states (no-op when none is held).
#[inline(always)]
pub(super) fn release_wind(m: &VehicleModel, wind: &mut crate::wind::HeldWind, group: &mut [VehicleState]) {
    if let (true, [a, b, c, d]) = (wind.is_held(), group) {
        wind.release(
            &m.wind,
            [&mut a.wind, &mut b.wind, &mut c.wind, &mut d.wind],
            [&mut a.wind_v_W, &mut b.wind_v_W, &mut c.wind_v_W, &mut d.wind_v_W],
        );
    }
}

/// The motion part of a full group's bodies held in lanes (for the controller and the wind).
pub struct MotionLanes<'a> {
    pub p_W: &'a [F4; 3],
    pub v_W: &'a [F4; 3],
    pub q_WB: &'a [F4; 4],
    pub w_B: &'a [F4; 3],
}

/// A full group's bodies held in lanes across the plain steps of one call (every vehicle active,
/// in the air, its control in lanes or none): lane `l` is vehicle `l`'s body and the states'
/// bodies are stale meanwhile. [`Self::release`] writes them back before anything else reads
/// them (per-vehicle control, a step that is not plain) and at the end of the call; only the
/// lane step, the lane controller and the group's wind read them in between. Saves the gather
/// and the scatter of every step (the same values: the same bits).
pub(super) struct HeldBodies<const R: usize> {
    /// Two buffers: the held bodies (`current`) and the next step's (the other), swapped after
    /// a plain step instead of copied.
    buffers: [BodyLanes<R>; 2],
    current: usize,
    held: bool,
}

impl<const R: usize> HeldBodies<R> {
    #[inline(always)]
    pub(super) fn new() -> Self {
        let zero = F4::splat(0.0);
        let x = BodyLanes {
            p_W: [zero; 3],
            v_W: [zero; 3],
            q_WB: [zero; 4],
            w_B: [zero; 3],
            rotor_w: [zero; R],
            servo_rad: zero,
        };
        Self {
            buffers: [x; 2],
            current: 0,
            held: false,
        }
    }

    #[inline(always)]
    pub(super) fn is_held(&self) -> bool {
        self.held
    }

    /// The current buffer (the held bodies, when held) and the spare one.
    #[inline(always)]
    pub(super) fn buffers(&mut self) -> (&BodyLanes<R>, &mut BodyLanes<R>) {
        let [a, b] = &mut self.buffers;
        if self.current == 0 {
            (a, b)
        } else {
            (b, a)
        }
    }

    /// The spare buffer (the last step's result).
    #[inline(always)]
    pub(super) fn spare(&self) -> &BodyLanes<R> {
        &self.buffers[self.current ^ 1]
    }

    /// Hold the spare buffer: the bodies of the full group `group` after a plain step (its
    /// states' bodies become stale).
    #[inline(always)]
    pub(super) fn hold_spare(&mut self, group: &[VehicleState]) {
        debug_assert_eq!(group.len(), LANES);
        self.current ^= 1;
        self.held = true;
    }

    /// Drop what is held without writing it back (the caller writes every state's body).
    #[inline(always)]
    pub(super) fn forget(&mut self) {
        self.held = false;
    }

    #[inline(always)]
    pub(super) fn motion(&self) -> MotionLanes<'_> {
        let x = &self.buffers[self.current];
        MotionLanes {
            p_W: &x.p_W,
            v_W: &x.v_W,
            q_WB: &x.q_WB,
            w_B: &x.w_B,
        }
    }

    /// Write the held bodies back into the group's states (no-op when none are held).
    #[inline(always)]
    pub(super) fn release(&mut self, group: &mut [VehicleState]) {
        if self.held {
            for (l, st) in group.iter_mut().enumerate() {
                self.buffers[self.current].write_lane(l, &mut st.body);
            }
            self.held = false;
        }
    }
}

/// The wind samples of the `active` vehicles of a group (`first` the first of them) for this
/// step, into `winds` (and each vehicle's `wind_v_W`): all at once
/// ([`crate::wind::WindModel::advance_group`] from the states, the same samples as per vehicle).
/// Vehicles at different steps (only possible if a caller set their states apart) take it one by
/// one. `held`: the group's motion when its bodies are held in lanes (the states' are stale).
#[inline(always)]
pub(super) fn group_wind(
    kernel: Kernel,
    m: &VehicleModel,
    group: &mut [VehicleState],
    active: &[bool; LANES],
    first: usize,
    winds: &mut [WindSample; LANES],
    held: Option<&MotionLanes<'_>>,
) {
    let dt = m.dt_s();
    let step = group[first].step_index;
    if m.wind.is_calm() {
        // Zero samples (`winds` starts so and is never written then), as advance_into gives.
        for (st, a) in group.iter_mut().zip(active) {
            if *a {
                st.wind_v_W = Vec3::zeros();
            }
        }
        return;
    }
    // The motion of each lane (held lanes: their own; else the state's, and lanes not active
    // take the first vehicle's).
    let (p_W, v_W) = match held {
        Some(x) => (*x.p_W, *x.v_W),
        None => {
            let mut p_W = [F4::splat(0.0); 3];
            let mut v_W = [F4::splat(0.0); 3];
            for l in 0..LANES {
                let b = &group[if l < group.len() && active[l] { l } else { first }].body;
                for i in 0..3 {
                    (p_W[i].0[l], v_W[i].0[l]) = (b.p_W[i], b.v_W[i]);
                }
            }
            (p_W, v_W)
        }
    };
    if group.iter().zip(active).all(|(st, a)| !a || st.step_index == step) {
        let mut states: [Option<&mut crate::wind::WindState>; LANES] = std::array::from_fn(|_| None);
        for (l, st) in group.iter_mut().enumerate() {
            if active[l] {
                states[l] = Some(&mut st.wind);
            }
        }
        let air = m
            .wind
            .advance_group(kernel, None, states, step as f64 * dt, dt, &p_W, &v_W)
            .expect("the group wind from the states covers every group");
        // Physical fidelity (the lane path's): the air velocity is the whole sample (the direct
        // force and torque stay zero in `winds`).
        for (l, (w, a)) in winds.iter_mut().zip(active).enumerate() {
            if *a {
                w.v_wind_W = Vec3::new(air[0].lane(l), air[1].lane(l), air[2].lane(l));
            }
        }
    } else {
        for (l, ((st, w), a)) in group.iter_mut().zip(winds.iter_mut()).zip(active).enumerate() {
            if *a {
                let t = st.step_index as f64 * dt;
                let p = Vec3::new(p_W[0].0[l], p_W[1].0[l], p_W[2].0[l]);
                let v = Vec3::new(v_W[0].0[l], v_W[1].0[l], v_W[2].0[l]);
                m.wind.advance_into(&mut st.wind, t, dt, &p, &v, w);
            }
        }
    }
    for ((st, w), a) in group.iter_mut().zip(winds.iter()).zip(active) {
        if *a {
            st.wind_v_W = w.v_wind_W;
        }
    }
}
