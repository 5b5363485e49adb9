//! Linear potential theory of our tanks' first sloshing modes (`TankShape::sloshing_mode`):
//! frequency, effective mass and the wall's viscous (Stokes) layer's damping ratio, the
//! table of docs/validation.md's wall law.
//!
//! ```sh
//! cargo run --release -p fmu-fluid --example sloshing_modes -- [FILL ...]
//! ```

use fluid::liquid::{LiquidParams, STANDARD_GRAVITY};
use fluid::tank::{SloshAxis, TankShape};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let fills: Vec<f64> = std::env::args().skip(1).map(|a| a.parse()).collect::<Result<_, _>>()?;
    let fills = if fills.is_empty() { vec![0.1, 0.5, 0.8, 0.9] } else { fills };
    let water = LiquidParams::default();
    let nu = water.viscosity / water.density;
    let tanks = [
        ("truck", TankShape::truck()),
        ("rail car", TankShape::rail_car()),
        ("box 2 × 1 × 1 m", TankShape::Box { length: 2.0, width: 1.0, height: 1.0 }),
    ];
    println!("| tank, fill | lateral ω [rad/s] | its mass | its layer ζ | longitudinal ω [rad/s] | its mass | its layer ζ |");
    println!("|---|---|---|---|---|---|---|");
    for (name, shape) in tanks {
        for &fill in &fills {
            let mut row = format!("| {name}, {fill} |");
            for axis in [SloshAxis::Lateral, SloshAxis::Longitudinal] {
                let m = shape.sloshing_mode(fill, STANDARD_GRAVITY, axis)?;
                let zeta = m.boundary_layer_damping(nu);
                row += &format!(" {:.4} | {:.4} | {zeta:.2e} |", m.omega, m.mass_fraction);
            }
            println!("{row}");
        }
    }
    Ok(())
}
