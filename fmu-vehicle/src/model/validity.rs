//! Where the truck leaves what the model represents: a road vehicle on its tires. The
//! FMU warns through the logger when it gets there (once each time) and discards a step
//! where going on is meaningless (a 1 MN vertical wrench once lifted it 26.7 m, every
//! tire unloaded, with fmi2OK).

use dynamics::State;
use fmi2::slave::ModelError;

use crate::truck::Truck;
use crate::variables::TIRE_COUNT;

/// Rise of the sprung mass above its ride height that ends a run [m]: beyond the
/// suspension's travel and the tires' radius (about 0.5 m together) no tire can touch
/// the road again soon, and the model's road, steering and tires mean nothing.
const MAX_RISE: f64 = 2.0;

/// Drift of the sprung mass's orientation quaternion from unit norm that is warned of,
/// and that ends a run: the constraint holds it to rounding (1e-15) in any real run.
const QUATERNION_WARNING: f64 = 1e-6;
const QUATERNION_LIMIT: f64 = 1e-2;

/// What has been warned of, and the warnings not yet logged.
#[derive(Clone, Debug)]
pub(super) struct Validity {
    /// Height of the sprung mass's centre in the reference pose [m].
    ride_height: f64,
    airborne: bool,
    quaternion: bool,
    pending: Vec<String>,
}

impl Validity {
    pub fn new(ride_height: f64) -> Validity {
        Validity { ride_height, airborne: false, quaternion: false, pending: Vec::new() }
    }

    /// The warnings since the last call.
    pub fn take(&mut self) -> Vec<String> {
        std::mem::take(&mut self.pending)
    }

    /// Checks `state` of `truck` at time `t` (the FMU's): a warning on entering a state
    /// the model does not represent, `Err(Discard)` where going on is meaningless.
    pub fn check(&mut self, truck: &Truck, state: &State, t: f64) -> Result<(), ModelError> {
        let tires = truck.tire_outputs(&state.q, &state.v);
        let on_ground = tires.iter().flatten().filter(|o| o.fz > 0.0).count();
        let airborne = on_ground == 0;
        let s = 7 * truck.sprung.0;
        let rise = state.q[s + 2] - self.ride_height;
        if airborne && rise > MAX_RISE {
            return Err(ModelError::Discard(format!(
                "t = {t} s: the truck's body is {rise:.2} m above its ride height with all {TIRE_COUNT} tires off the ground: it has left the road, which the model does not represent (more than {MAX_RISE} m)"
            )));
        }
        if airborne && !self.airborne {
            self.pending.push(format!(
                "t = {t} s: all {TIRE_COUNT} tires are off the ground (body {rise:.3} m above its ride height): the truck is airborne, which a road-vehicle model does not represent"
            ));
        }
        self.airborne = airborne;
        let norm = state.q[s + 3..s + 7].iter().map(|x| x * x).sum::<f64>().sqrt();
        let drift = (norm - 1.0).abs();
        // NaN (a lost state) fails too.
        if drift.is_nan() || drift > QUATERNION_LIMIT {
            return Err(ModelError::Discard(format!(
                "t = {t} s: the body's orientation quaternion has norm {norm}: the rotation is lost (more than {QUATERNION_LIMIT} from unit)"
            )));
        }
        if drift > QUATERNION_WARNING && !self.quaternion {
            self.pending.push(format!(
                "t = {t} s: the body's orientation quaternion has norm {norm}, {drift:.1e} from unit"
            ));
        }
        self.quaternion = drift > QUATERNION_WARNING;
        Ok(())
    }
}
