//! The quarter vehicle: half a bogie with two wheels (paper Section 4.1, Table 4).
//!
//! One rail side: half the bogie frame (mass and pitch inertia), carrying the static share of
//! the car body as a constant force, two wheels each with half a wheelset's unsprung mass,
//! a primary spring and damper per wheel. Degrees of freedom (downwards positive):
//! frame bounce z_b, frame pitch φ (leading end down positive), wheel 1 (leading) z_1,
//! wheel 2 (trailing) z_2. Static wheel load P = axle_load·g/2; the constant body force is
//! 2P − g·(bogie_mass + unsprung_mass), so that each wheel statically carries exactly P.
//!
//! Table 4 gives axle load, unsprung mass and speed. The paper gives no bogie data; the
//! other values are assumed typical figures for a locomotive bogie and a laden freight
//! three-piece/Y25-type bogie and are marked as such (see docs/engine.md).

use serde::{Deserialize, Serialize};

use crate::contact::ContactParams;
use crate::param;
use crate::params::{check_all, ParamSpec, Range};
use crate::{Error, Result, GRAVITY};

/// Vehicle parameters (one rail side: half a bogie, two wheels). SI units.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct VehicleParams {
    /// Running speed [m/s].
    pub speed: f64,
    /// Mass per axle \[kg\]; static wheel load = axle_load·g/2.
    pub axle_load: f64,
    /// Unsprung mass per wheelset \[kg\]; each modelled wheel carries half.
    pub unsprung_mass: f64,
    /// Half the bogie frame mass \[kg\].
    pub bogie_mass: f64,
    /// Half the bogie frame pitch inertia [kg·m²].
    pub bogie_pitch_inertia: f64,
    /// Primary suspension stiffness per wheel [N/m].
    pub primary_stiffness: f64,
    /// Primary suspension damping per wheel [N·s/m].
    pub primary_damping: f64,
    /// Distance between the two wheels \[m\].
    pub wheelbase: f64,
    /// Wheel–rail contact.
    pub contact: ContactParams,
}

/// The running speed, `vehicle.speed`: the one tunable parameter (the engine checks a
/// speed change and a restored passage against its range too).
pub const SPEED: ParamSpec<VehicleParams> = ParamSpec {
    name: "vehicle.speed",
    unit: "m/s",
    description: "Running speed; a change takes effect from the next passage",
    default: None,
    range: Range::Closed(0.1, 150.0),
    tunable: true,
    source: "Table 4 via the packaged vehicle preset (Class 91: 200 km/h; freight: 80 km/h)",
    get: |v| v.speed,
    set: |v, x| v.speed = x,
};

/// The presets of Table 4.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum VehiclePreset {
    Class91,
    Freight,
}

impl std::str::FromStr for VehiclePreset {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s.to_ascii_lowercase().as_str() {
            "class91" => Ok(Self::Class91),
            "freight" => Ok(Self::Freight),
            _ => Err(Error::invalid("vehicle", s, "class91 or freight")),
        }
    }
}

impl VehicleParams {
    /// Table 4 presets.
    ///
    /// | | Class 91 | laden freight | source |
    /// |---|---|---|---|
    /// | speed | 200 km/h | 80 km/h | Table 4 |
    /// | axle load | 20 t | 22.5 t | Table 4 |
    /// | unsprung mass per wheelset | 1300 kg | 1350 kg | Table 4 |
    /// | half frame mass | 1300 kg | 650 kg | assumed: locomotive frame ≈ 2.6 t (with motors' suspended share not included), freight frame ≈ 1.3 t |
    /// | half frame pitch inertia | 1200 kg·m² | 200 kg·m² | assumed: ≈ m·(wb² + depth²)/12 of the frames above |
    /// | primary stiffness per wheel | 1.2 MN/m | 2.0 MN/m | assumed typical: soft locomotive primary coil springs; stiff laden freight primary |
    /// | primary damping per wheel | 20 kN·s/m | 15 kN·s/m | assumed typical (freight: viscous equivalent of friction damping) |
    /// | wheelbase | 3.35 m | 1.8 m | assumed: typical locomotive bogie; Y25 freight bogie 1.8 m |
    /// | Hertz constant | 8.7e10 N/m^1.5 | same | see [`ContactParams`] |
    pub fn preset(p: VehiclePreset) -> Self {
        match p {
            VehiclePreset::Class91 => Self {
                speed: 200.0 / 3.6,
                axle_load: 20_000.0,
                unsprung_mass: 1300.0,
                bogie_mass: 1300.0,
                bogie_pitch_inertia: 1200.0,
                primary_stiffness: 1.2e6,
                primary_damping: 20e3,
                wheelbase: 3.35,
                contact: ContactParams::default(),
            },
            VehiclePreset::Freight => Self {
                speed: 80.0 / 3.6,
                axle_load: 22_500.0,
                unsprung_mass: 1350.0,
                bogie_mass: 650.0,
                bogie_pitch_inertia: 200.0,
                primary_stiffness: 2.0e6,
                primary_damping: 15e3,
                wheelbase: 1.8,
                contact: ContactParams::default(),
            },
        }
    }

    /// Static wheel load P = axle_load·g/2 \[N\].
    pub fn static_wheel_load(&self) -> f64 {
        self.axle_load * GRAVITY / 2.0
    }

    /// Mass of one modelled wheel (half a wheelset) \[kg\].
    pub fn wheel_mass(&self) -> f64 {
        0.5 * self.unsprung_mass
    }

    /// Constant downward force of the car body on the half bogie \[N\]:
    /// 2P − g·(bogie_mass + unsprung_mass).
    pub fn body_force(&self) -> f64 {
        2.0 * self.static_wheel_load() - GRAVITY * (self.bogie_mass + self.unsprung_mass)
    }

    /// Every vehicle parameter (the FMU's `vehicle.*`, in value-reference order).
    pub const SPEC: &'static [ParamSpec<Self>] = &[
        SPEED,
        param!("vehicle.axleLoad", "kg", Range::Closed(1000.0, 50_000.0),
            "Mass per axle; static wheel load is axleLoad*g/2",
            "Table 4 via the packaged vehicle preset (Class 91: 20 t; freight: 22.5 t)",
            |v| v.axle_load, |v, x| v.axle_load = x),
        param!("vehicle.unsprungMass", "kg", Range::Closed(50.0, 10_000.0),
            "Unsprung mass per wheelset; each modelled wheel carries half",
            "Table 4 via the packaged vehicle preset (Class 91: 1300 kg; freight: 1350 kg)",
            |v| v.unsprung_mass, |v, x| v.unsprung_mass = x),
        param!("vehicle.bogieMass", "kg", Range::Closed(10.0, 20_000.0),
            "Half the bogie frame mass",
            "assumed typical bogie frame (vehicle module, docs/engine.md): Class 91 1300 kg, freight 650 kg",
            |v| v.bogie_mass, |v, x| v.bogie_mass = x),
        param!("vehicle.bogiePitchInertia", "kg.m2", Range::Closed(1.0, 100_000.0),
            "Half the bogie frame pitch inertia",
            "assumed: about m*(wb^2 + depth^2)/12 of the frame (vehicle module, docs/engine.md)",
            |v| v.bogie_pitch_inertia, |v, x| v.bogie_pitch_inertia = x),
        param!("vehicle.primaryStiffness", "N/m", Range::Closed(1e4, 1e9),
            "Primary suspension stiffness per wheel",
            "assumed typical primary suspension (vehicle module, docs/engine.md)",
            |v| v.primary_stiffness, |v, x| v.primary_stiffness = x),
        param!("vehicle.primaryDamping", "N.s/m", Range::Closed(0.0, 1e7),
            "Primary suspension damping per wheel",
            "assumed typical primary damping (vehicle module, docs/engine.md)",
            |v| v.primary_damping, |v, x| v.primary_damping = x),
        param!("vehicle.wheelbase", "m", Range::Closed(0.5, 20.0),
            "Distance between the two wheels",
            "assumed typical bogie wheelbase: locomotive 3.35 m, Y25 freight 1.8 m (vehicle module)",
            |v| v.wheelbase, |v, x| v.wheelbase = x),
    ];

    /// Ranges from [`Self::SPEC`], then the cross-check of axle load against the masses.
    pub fn validate(&self) -> Result<()> {
        check_all(Self::SPEC, self)?;
        self.contact.validate()?;
        if self.body_force() <= 0.0 {
            return Err(Error::invalid(
                "vehicle.axleLoad",
                self.axle_load,
                format!(
                    "more than unsprungMass + bogieMass = {} kg (the axle load includes the half bogie and the wheelset)",
                    self.unsprung_mass + self.bogie_mass
                ),
            ));
        }
        Ok(())
    }
}

/// The half bogie's matrices (paper Section 4.1), DOFs [z_b, φ, z_1, z_2] downwards
/// positive: mass, primary stiffness and damping, and the constant loads (car body share
/// and self-weight).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleMatrices {
    /// Diagonal mass [kg, kg·m²].
    pub m: [f64; 4],
    pub k: [[f64; 4]; 4],
    pub c: [[f64; 4]; 4],
    /// Constant downward loads [N, N·m].
    pub f: [f64; 4],
}

impl VehicleParams {
    /// Mass, stiffness, damping and constant loads of the half bogie; primary spring i
    /// (wheel i, at l_i = ±wheelbase/2 from the frame's centre) stretches by
    /// e_i = z_b + l_i φ − z_i.
    #[allow(clippy::needless_range_loop)] // b_r b_s, as the formula reads
    pub fn matrices(&self) -> VehicleMatrices {
        let l = [0.5 * self.wheelbase, -0.5 * self.wheelbase];
        let mut k = [[0.0; 4]; 4];
        let mut c = [[0.0; 4]; 4];
        for (i, &li) in l.iter().enumerate() {
            let b = {
                let mut b = [1.0, li, 0.0, 0.0];
                b[2 + i] = -1.0;
                b
            };
            for r in 0..4 {
                for s in 0..4 {
                    k[r][s] += self.primary_stiffness * b[r] * b[s];
                    c[r][s] += self.primary_damping * b[r] * b[s];
                }
            }
        }
        let mw = self.wheel_mass();
        VehicleMatrices {
            m: [self.bogie_mass, self.bogie_pitch_inertia, mw, mw],
            k,
            c,
            f: [
                self.body_force() + self.bogie_mass * GRAVITY,
                0.0,
                mw * GRAVITY,
                mw * GRAVITY,
            ],
        }
    }

    /// Static state [z_b, φ, z_1, z_2] with the wheels at `zw` \[m\]: each primary spring
    /// carries half the frame's constant load (statically determinate half bogie).
    pub fn static_state(&self, zw: [f64; 2]) -> [f64; 4] {
        let q = 0.5 * self.matrices().f[0];
        let e = q / self.primary_stiffness;
        let zb1 = zw[0] + e;
        let zb2 = zw[1] + e;
        [
            0.5 * (zb1 + zb2),
            (zb1 - zb2) / self.wheelbase,
            zw[0],
            zw[1],
        ]
    }
}

impl Default for VehicleParams {
    /// The Class 91 preset.
    fn default() -> Self {
        Self::preset(VehiclePreset::Class91)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_static_state_carries_the_static_wheel_load_on_each_wheel() {
        for preset in [VehiclePreset::Class91, VehiclePreset::Freight] {
            let v = VehicleParams::preset(preset);
            let vm = v.matrices();
            let z = v.static_state([1e-3, 3e-3]);
            // K·z = f + contact reactions: −P on each wheel (upwards), none on the frame
            let p = v.static_wheel_load();
            for r in 0..4 {
                let kz: f64 = (0..4).map(|s| vm.k[r][s] * z[s]).sum();
                let reaction = if r >= 2 { -p } else { 0.0 };
                let scale = if r == 1 { p * v.wheelbase } else { p };
                assert!(
                    (kz - vm.f[r] - reaction).abs() < 1e-9 * scale,
                    "{preset:?} row {r}: {kz} vs {}",
                    vm.f[r] + reaction
                );
            }
            // K and C symmetric, the frame's rigid bounce with the wheels stretches nothing
            for r in 0..4 {
                for s in 0..4 {
                    assert_eq!(vm.k[r][s], vm.k[s][r]);
                    assert_eq!(vm.c[r][s], vm.c[s][r]);
                }
                let rigid = vm.k[r][0] + vm.k[r][2] + vm.k[r][3];
                assert!(rigid.abs() < 1e-9 * v.primary_stiffness, "row {r}: {rigid}");
            }
            assert_eq!(
                vm.m,
                [
                    v.bogie_mass,
                    v.bogie_pitch_inertia,
                    v.wheel_mass(),
                    v.wheel_mass()
                ]
            );
        }
    }
}
