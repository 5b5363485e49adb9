//! The tank port of DESIGN.md's contract, as the types every model and the master share:
//! the tank frame's motion ([`TankMotion`], `tank.*`) going to the liquid and the
//! liquid's wrench ([`Wrench`], `wrench.*`) coming back. Both are generic over the scalar,
//! so dual numbers carry a seed or the inputs' rates through a model
//! (`fmi2GetDirectionalDerivative`, `fmi2GetRealOutputDerivatives`).
//!
//! [`TankPort`] and [`WrenchPort`] are the value references of one port's variables:
//! every model reads and writes its port through them, under the prefix of its tank
//! (`tank`, or `car[1].tank` for a vehicle with several), with one conversion from the
//! FMI values each way.

use std::ops::{Add, AddAssign, Neg};

use nalgebra::{Matrix3, Quaternion, RealField, UnitQuaternion, Vector3, Vector4};

/// Pose, velocity and acceleration of the tank frame (or of any body frame), all in the
/// world frame (DESIGN.md conventions).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TankMotion<T: RealField + Copy = f64> {
    /// Position of the origin r \[m\] (`tank.r`).
    pub r: Vector3<T>,
    /// Orientation (w, x, y, z), frame axes to world (`tank.q`), as given: a vehicle
    /// gives a unit quaternion, an FMI input is normalized where it is used
    /// ([`TankMotion::orientation`]).
    pub q: Vector4<T>,
    /// Velocity of the origin \[m/s\] (`tank.v`).
    pub v: Vector3<T>,
    /// Angular velocity ω \[rad/s\] (`tank.w`).
    pub w: Vector3<T>,
    /// Acceleration of the origin \[m/s²\] (`tank.a`).
    pub a: Vector3<T>,
    /// Angular acceleration α \[rad/s²\] (`tank.dw`).
    pub dw: Vector3<T>,
}

impl<T: RealField + Copy> TankMotion<T> {
    /// At rest at the origin, level: the fluid.fmu inputs' start values.
    pub fn at_rest() -> TankMotion<T> {
        let zero = Vector3::zeros();
        TankMotion { r: zero, q: Vector4::x(), v: zero, w: zero, a: zero, dw: zero }
    }

    /// The orientation as a unit quaternion (`q` normalized). A multibody model turns
    /// its frames with its own rotation of the Euler parameters
    /// ([`crate::multibody::rotation`]), which equals this one to rounding.
    pub fn orientation(&self) -> UnitQuaternion<T> {
        let q = self.q;
        UnitQuaternion::from_quaternion(Quaternion::new(q[0], q[1], q[2], q[3]))
    }
}

/// The components (w, x, y, z) of a unit quaternion, scalar first as at the port
/// (nalgebra stores x, y, z, w).
pub fn scalar_first<T: RealField + Copy>(u: &UnitQuaternion<T>) -> Vector4<T> {
    Vector4::new(u.w, u.i, u.j, u.k)
}

impl<T: RealField + Copy> Default for TankMotion<T> {
    fn default() -> Self {
        TankMotion::at_rest()
    }
}

/// A force \[N\] and a torque \[N·m\] about a stated point, in a stated frame; at the
/// port, the liquid's wrench on the tank in the world frame about the tank origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wrench<T: RealField + Copy = f64> {
    pub force: Vector3<T>,
    pub torque: Vector3<T>,
}

impl<T: RealField + Copy> Wrench<T> {
    /// Both vectors turned by `a` (the same point, another frame's components).
    pub fn rotated(&self, a: &Matrix3<T>) -> Wrench<T> {
        Wrench { force: a * self.force, torque: a * self.torque }
    }

    /// Both vectors times `s`.
    pub fn scaled(&self, s: T) -> Wrench<T> {
        Wrench { force: self.force * s, torque: self.torque * s }
    }
}

impl<T: RealField + Copy> Default for Wrench<T> {
    fn default() -> Self {
        Wrench { force: Vector3::zeros(), torque: Vector3::zeros() }
    }
}

impl<T: RealField + Copy> Neg for Wrench<T> {
    type Output = Wrench<T>;
    fn neg(self) -> Wrench<T> {
        Wrench { force: -self.force, torque: -self.torque }
    }
}

impl<T: RealField + Copy> Add for Wrench<T> {
    type Output = Wrench<T>;
    fn add(self, other: Wrench<T>) -> Wrench<T> {
        Wrench { force: self.force + other.force, torque: self.torque + other.torque }
    }
}

impl<T: RealField + Copy> AddAssign for Wrench<T> {
    fn add_assign(&mut self, other: Wrench<T>) {
        *self = *self + other;
    }
}

/// Value references of a tank port's motion variables (`{prefix}.r[1..3]` ...).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TankPort {
    pub r: [u32; 3],
    pub q: [u32; 4],
    pub v: [u32; 3],
    pub w: [u32; 3],
    pub a: [u32; 3],
    pub dw: [u32; 3],
}

/// The value references of `{prefix}.{name}[1..N]`, by `vr` of each variable's name.
fn vector<const N: usize, E>(
    vr: &impl Fn(&str) -> Result<u32, E>,
    prefix: &str,
    name: &str,
) -> Result<[u32; N], E> {
    let mut out = [0; N];
    for (i, o) in out.iter_mut().enumerate() {
        *o = vr(&format!("{prefix}.{name}[{}]", i + 1))?;
    }
    Ok(out)
}

impl TankPort {
    /// The port under `prefix` (`tank`), each variable's value reference from `vr`
    /// (the model's variable table; its error names the missing variable).
    pub fn resolve<E>(prefix: &str, vr: impl Fn(&str) -> Result<u32, E>) -> Result<TankPort, E> {
        Ok(TankPort {
            r: vector(&vr, prefix, "r")?,
            q: vector(&vr, prefix, "q")?,
            v: vector(&vr, prefix, "v")?,
            w: vector(&vr, prefix, "w")?,
            a: vector(&vr, prefix, "a")?,
            dw: vector(&vr, prefix, "dw")?,
        })
    }

    /// The motion whose components `value` gives by value reference (an f64 input, or a
    /// dual number lifted from it).
    pub fn read<T: RealField + Copy>(&self, value: impl Fn(u32) -> T) -> TankMotion<T> {
        let v = |vrs: [u32; 3]| Vector3::from(vrs.map(&value));
        TankMotion {
            r: v(self.r),
            q: Vector4::from(self.q.map(&value)),
            v: v(self.v),
            w: v(self.w),
            a: v(self.a),
            dw: v(self.dw),
        }
    }

    /// Writes `m` into the Real values `real` (indexed by value reference).
    pub fn write(&self, m: &TankMotion<f64>, real: &mut [f64]) {
        let mut put = |vrs: &[u32], x: &[f64]| {
            for (&vr, &x) in vrs.iter().zip(x) {
                real[vr as usize] = x;
            }
        };
        put(&self.r, m.r.as_slice());
        put(&self.q, m.q.as_slice());
        put(&self.v, m.v.as_slice());
        put(&self.w, m.w.as_slice());
        put(&self.a, m.a.as_slice());
        put(&self.dw, m.dw.as_slice());
    }
}

/// Value references of a port's wrench variables (`{prefix}.f[1..3]`, `{prefix}.t[1..3]`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WrenchPort {
    pub force: [u32; 3],
    pub torque: [u32; 3],
}

impl WrenchPort {
    /// The port under `prefix` (`wrench`), as [`TankPort::resolve`].
    pub fn resolve<E>(prefix: &str, vr: impl Fn(&str) -> Result<u32, E>) -> Result<WrenchPort, E> {
        Ok(WrenchPort { force: vector(&vr, prefix, "f")?, torque: vector(&vr, prefix, "t")? })
    }

    /// The wrench whose components `value` gives by value reference.
    pub fn read<T: RealField + Copy>(&self, value: impl Fn(u32) -> T) -> Wrench<T> {
        Wrench {
            force: Vector3::from(self.force.map(&value)),
            torque: Vector3::from(self.torque.map(&value)),
        }
    }

    /// Writes `w` into the Real values `real` (indexed by value reference).
    pub fn write(&self, w: &Wrench<f64>, real: &mut [f64]) {
        for i in 0..3 {
            real[self.force[i] as usize] = w.force[i];
            real[self.torque[i] as usize] = w.torque[i];
        }
    }

    /// The component of `w` that value reference `vr` names, if it is one of this port's.
    pub fn component<T: RealField + Copy>(&self, vr: u32, w: &Wrench<T>) -> Option<T> {
        (0..3).find_map(|i| {
            (self.force[i] == vr)
                .then_some(w.force[i])
                .or_else(|| (self.torque[i] == vr).then_some(w.torque[i]))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(name: &str) -> Result<u32, String> {
        let names = ["r", "q", "v", "w", "a", "dw"];
        let sizes = [3, 4, 3, 3, 3, 3];
        let mut vr = 0;
        for (n, size) in names.iter().zip(sizes) {
            for i in 1..=size {
                if name == format!("car[1].tank.{n}[{i}]") {
                    return Ok(vr);
                }
                vr += 1;
            }
        }
        Err(format!("no variable '{name}'"))
    }

    #[test]
    fn a_port_reads_back_what_it_writes() {
        let port = TankPort::resolve("car[1].tank", table).unwrap();
        let m = TankMotion {
            r: Vector3::new(1.0, 2.0, 3.0),
            q: Vector4::new(0.5, 0.5, 0.5, 0.5),
            v: Vector3::new(4.0, 5.0, 6.0),
            w: Vector3::new(7.0, 8.0, 9.0),
            a: Vector3::new(10.0, 11.0, 12.0),
            dw: Vector3::new(13.0, 14.0, 15.0),
        };
        let mut real = vec![f64::NAN; 19];
        port.write(&m, &mut real);
        assert_eq!(port.read(|vr| real[vr as usize]), m);
    }

    #[test]
    fn a_missing_variable_is_named() {
        let e = TankPort::resolve("tank", table).unwrap_err();
        assert_eq!(e, "no variable 'tank.r[1]'");
    }

    #[test]
    fn wrench_components_are_found_by_value_reference() {
        let port = WrenchPort { force: [3, 4, 5], torque: [6, 7, 8] };
        let w = Wrench { force: Vector3::new(1.0, 2.0, 3.0), torque: Vector3::new(4.0, 5.0, 6.0) };
        assert_eq!(port.component(4, &w), Some(2.0));
        assert_eq!(port.component(8, &w), Some(6.0));
        assert_eq!(port.component(9, &w), None);
        let mut real = vec![0.0; 9];
        port.write(&w, &mut real);
        assert_eq!(port.read(|vr| real[vr as usize]), w);
    }
}
