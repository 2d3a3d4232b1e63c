//! The Dryden update of a lane group, 4-wide: the due lanes of a group read from and written to
//! their states ([`DrydenWind::update_group`]) or held in lanes by the caller
//! ([`DrydenWind::update_lanes`]), with the AVX2 and portable instances of
//! [`DrydenWind::update_of`].

use rand_pcg::Pcg64Mcg;

use super::{DrydenState, DrydenWind, FiltersOf};
use crate::math::Vec3;
use crate::simd::real::{avx2_available, Real, F4, LANES};
use crate::simd::Kernel;

impl DrydenWind {
    /// The update of the lanes of a group marked `due` (a state whose `steps_to_update` is 0),
    /// as [`Self::advance_held`] does it for each: sample at its position `p_W` with the airspeed
    /// |`v_rel_W`|, propagate over `interval_s` (= `every` physics steps), hold the sample for
    /// `every` steps; returns the samples (lanes not due: copies of a due lane). 4-wide; lanes
    /// not due carry copies of a due lane and are discarded.
    #[allow(clippy::too_many_arguments)] // the group's lanes, their motion and the update interval
    #[inline(always)] // into the group loop (built with AVX2 there)
    pub fn update_group(
        &self,
        kernel: Kernel,
        lanes: &mut [Option<(&mut DrydenState, &mut Pcg64Mcg)>; LANES],
        due: [bool; LANES],
        p_W: &[&Vec3; LANES],
        v_rel_W: &[Vec3; LANES],
        interval_s: f64,
        every: u64,
    ) -> [F4; 3] {
        let Some(first) = (0..LANES).find(|&l| due[l] && lanes[l].is_some()) else {
            return [F4::splat(0.0); 3];
        };
        let propagates = Self::propagates(interval_s);
        let mut normals = [[0.0; 5]; LANES];
        let mut x = [FiltersOf {
            x_u: 0.0,
            x_v: [0.0; 2],
            x_w: [0.0; 2],
        }; LANES];
        for l in 0..LANES {
            if let (true, Some((s, rng))) = (due[l], &mut lanes[l]) {
                if propagates {
                    normals[l] = Self::draw_normals(rng);
                }
                x[l] = FiltersOf {
                    x_u: s.x_u,
                    x_v: s.x_v,
                    x_w: s.x_w,
                };
            }
        }
        let src: [usize; LANES] = std::array::from_fn(|l| if due[l] && lanes[l].is_some() { l } else { first });
        // The lane vector of g(source lane) (statically dispatched: a `dyn` closure per lane
        // here cost an indirect call per value).
        #[inline(always)]
        fn lane(src: &[usize; LANES], g: impl Fn(usize) -> f64) -> F4 {
            F4([g(src[0]), g(src[1]), g(src[2]), g(src[3])])
        }
        let mut f = FiltersOf {
            x_u: lane(&src, |l| x[l].x_u),
            x_v: [lane(&src, |l| x[l].x_v[0]), lane(&src, |l| x[l].x_v[1])],
            x_w: [lane(&src, |l| x[l].x_w[0]), lane(&src, |l| x[l].x_w[1])],
        };
        let h_m = match self.altitude_m {
            Some(h) => F4::splat(h),
            None => lane(&src, |l| p_W[l].z),
        };
        let v_rel = [
            lane(&src, |l| v_rel_W[l].x),
            lane(&src, |l| v_rel_W[l].y),
            lane(&src, |l| v_rel_W[l].z),
        ];
        let n = propagates.then(|| {
            let k = |k: usize| lane(&src, |l| normals[l][k]);
            [k(0), k(1), k(2), k(3), k(4)]
        });
        let out = self.update_lanes(kernel, &mut f, h_m, v_rel, interval_s, n);
        for l in 0..LANES {
            if let (true, Some((s, _))) = (due[l], &mut lanes[l]) {
                (s.x_u, s.x_v, s.x_w) = (
                    f.x_u.lane(l),
                    [f.x_v[0].lane(l), f.x_v[1].lane(l)],
                    [f.x_w[0].lane(l), f.x_w[1].lane(l)],
                );
                s.held_v_W = Vec3::new(out[0].lane(l), out[1].lane(l), out[2].lane(l));
                s.steps_to_update = every.max(1) - 1;
            }
        }
        out
    }

    /// [`Self::update_of`] for a lane group (`kernel` picks AVX2 or portable).
    #[inline(always)]
    pub(crate) fn update_lanes(
        &self,
        kernel: Kernel,
        f: &mut FiltersOf<F4>,
        h_m: F4,
        v_rel_W: [F4; 3],
        dt_s: f64,
        n: Option<[F4; 5]>,
    ) -> [F4; 3] {
        #[cfg(target_arch = "x86_64")]
        {
            if kernel == Kernel::LanesAvx2 && avx2_available() {
                // SAFETY: the CPU supports AVX2 (checked just above).
                return unsafe { update_avx2(self, f, h_m, v_rel_W, dt_s, n) };
            }
        }
        let _ = kernel;
        update_portable(self, f, h_m, v_rel_W, dt_s, n)
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn update_avx2(
    w: &DrydenWind,
    f: &mut FiltersOf<F4>,
    h_m: F4,
    v_rel_W: [F4; 3],
    dt_s: f64,
    n: Option<[F4; 5]>,
) -> [F4; 3] {
    use crate::simd::avx4::{recast, recast_mut, Avx4};
    // SAFETY: FiltersOf is repr(C) over its lane type, the others arrays of it; F4 and Avx4 share
    // a layout.
    let (f, h, v, na): (&mut FiltersOf<Avx4>, Avx4, [Avx4; 3], Option<[Avx4; 5]>) =
        unsafe { (recast_mut(f), recast(&h_m), recast(&v_rel_W), n.map(|n| recast(&n))) };
    let out = w.update_of(f, h, v, dt_s, na);
    // SAFETY: as above.
    unsafe { recast(&out) }
}

#[inline(never)]
fn update_portable(
    w: &DrydenWind,
    f: &mut FiltersOf<F4>,
    h_m: F4,
    v_rel_W: [F4; 3],
    dt_s: f64,
    n: Option<[F4; 5]>,
) -> [F4; 3] {
    w.update_of(f, h_m, v_rel_W, dt_s, n)
}
