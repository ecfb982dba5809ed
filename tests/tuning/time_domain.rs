//! The sea tune's time-domain answer on kim2020 (issue 26): the actuator rate the answer says
//! it would need, checked on the full lumped line. The committed report's summary holds the
//! answer (h/slow/ss4/realistic needs ≥ 23 °/s with the file's gains); here the full model
//! runs that scenario over the same four random-amplitude realisations at 23 °/s (no departure)
//! and at 22 °/s (a departure): the full model's departure ends within (22, 23] °/s, so the
//! condensed bisection's answer is within 1 °/s of the full model's.

use crate::common;

use towfish_opt::analysis::ramp_of;
use towfish_opt::sea::{Amplitudes, HeaveTrack, Realisation, ShipMotion};
use towfish_opt::seakeeping::run_cable;
use towfish_opt::tuning::sea_loops;

/// The largest share of analysed time saturated or rate-limited over the four seeds, full model.
fn worst_share(rate_degps: f64) -> f64 {
    let p = common::kim2020();
    let mut spec = p.tuning.clone().unwrap();
    // Design h alone (the max-margin point is another design of the set).
    spec.include_max_margin = false;
    let sea = spec.sea.clone().unwrap();
    let mut loops = sea_loops(&p, &spec, &sea, None).unwrap();
    let l = loops
        .iter_mut()
        .find(|l| l.name == "h/slow/realistic")
        .expect("design h at the slow condition with the realistic actuator");
    l.setup.sim.actuator.rate_limit = Some(rate_degps.to_radians());
    let state = p.sea_states.iter().find(|s| s.name == "ss4").unwrap();
    (0..sea.seeds as u64)
        .map(|j| {
            let r =
                Realisation::for_seed(state, l.setup.sim.speed, state.seed + j, Amplitudes::Random);
            let track = HeaveTrack::new(
                &ShipMotion::Irregular(r),
                l.setup.sim.dt,
                l.setup.sim.horizon,
                ramp_of(l.setup.warmup),
            );
            let m = run_cable(&l.setup, &|t| track.at(t), &mut ())
                .unwrap()
                .metrics;
            m.saturated_time.max(m.rate_limited_time) / m.analysed
        })
        .fold(0.0, f64::max)
}

#[test]
fn the_needed_rate_limit_holds_on_the_full_model() {
    let limit = common::kim2020()
        .tuning
        .unwrap()
        .sea
        .unwrap()
        .max_saturated_fraction;
    let at_answer = worst_share(23.0);
    let below = worst_share(22.0);
    assert!(at_answer <= limit, "23 °/s: share {at_answer} > {limit}");
    assert!(below > limit, "22 °/s: share {below} ≤ {limit}");
}
