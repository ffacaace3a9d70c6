//! `tracksettle passage`: one vehicle passage, one row per measured sleeper.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::PathBuf;

macro_rules! outln {
    ($o:expr, $($t:tt)*) => {{
        let _ = writeln!($o, $($t)*);
    }};
}
use std::time::Instant;

use tracksettle::dynamics::{Passage, SolverParams};
use tracksettle::track::{FeedbackMode, Track};
use tracksettle::vehicle::{VehicleParams, VehiclePreset};
use tracksettle::{Error, Result};

#[derive(clap::Args, Debug)]
pub struct PassageArgs {
    /// Vehicle preset (paper Table 4): class91 or freight.
    #[arg(long, default_value = "class91")]
    pub vehicle: String,
    /// Track: case1, case2 or a stiffness file (data/tracks/README.md).
    #[arg(long, default_value = "case1")]
    pub track: String,
    /// Speed [m/s] (km/h ÷ 3.6; default: the preset's, 55.6 m/s = 200 km/h for class91,
    /// 22.2 m/s = 80 km/h for freight).
    #[arg(long)]
    pub speed: Option<f64>,
    /// Replace every measured sleeper's trackbed stiffness by this value [N/m].
    #[arg(long)]
    pub uniform_stiffness: Option<f64>,
    /// Scale of the initial rail irregularity (1 as packaged, 0 = smooth rail).
    #[arg(long)]
    pub irregularity_scale: Option<f64>,
    /// Settlement feedback: rail (the paper's, as rail irregularity) or interface
    /// (at the sleeper–ballast interface, tension-free trackbed, self-weight included).
    #[arg(long, default_value = "rail")]
    pub feedback: String,
    /// Time step of the Newmark integration [s].
    #[arg(long, default_value_t = SolverParams::default().time_step)]
    pub time_step: f64,
    /// Rail elements per sleeper bay.
    #[arg(long, default_value_t = SolverParams::default().elements_per_bay)]
    pub elements_per_bay: usize,
    /// Integrate the whole track instead of a window travelling with the vehicle.
    #[arg(long)]
    pub no_window: bool,
    /// CSV output with a header row (SI units).
    #[arg(long)]
    pub csv: bool,
}

pub fn run(a: PassageArgs) -> Result<()> {
    let preset: VehiclePreset = a.vehicle.parse()?;
    let mut vehicle = VehicleParams::preset(preset);
    if let Some(v) = a.speed {
        vehicle.speed = v;
    }
    let mut track = match a.track.as_str() {
        "case1" => Track::case1(),
        "case2" => Track::case2(),
        f => {
            let p = PathBuf::from(f);
            if !p.exists() {
                return Err(Error::input(
                    f,
                    "no such track file (use case1, case2 or a stiffness CSV file)",
                ));
            }
            Track::from_file(&p)?
        }
    };
    if let Some(k) = a.uniform_stiffness {
        if !(k.is_finite() && k > 0.0) {
            return Err(Error::invalid(
                "--uniform-stiffness",
                k,
                "a finite number > 0 N/m",
            ));
        }
        track.stiffness.iter_mut().for_each(|s| *s = k);
    }
    if let Some(s) = a.irregularity_scale {
        track.irregularity_scale = s;
    }
    track.feedback = match a.feedback.as_str() {
        "rail" => FeedbackMode::RailIrregularity,
        "interface" => FeedbackMode::SleeperBallast,
        f => return Err(Error::invalid("--feedback", f, "rail or interface")),
    };
    let mut solver = SolverParams {
        time_step: a.time_step,
        elements_per_bay: a.elements_per_bay,
        ..SolverParams::default()
    };
    if a.no_window {
        solver.window = false;
    }
    let t0 = Instant::now();
    let mut p = Passage::new(&track, &vehicle, &solver)?;
    let r = p.run()?;
    let wall = t0.elapsed();
    let mut out = String::new();
    if a.csv {
        outln!(out, "sleeper,stiffness,force_peak,deflection_peak,stress_peak,pad_force_peak,wheel_load_peak");
        for (i, s) in r.sleepers.iter().enumerate() {
            outln!(
                out,
                "{},{},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e}",
                i + 1,
                track.stiffness[i],
                s.ballast_force,
                s.deflection,
                s.ballast_stress,
                s.pad_force,
                s.wheel_load
            );
        }
    } else {
        outln!(out,
            "# {:?} at {:.2} m/s ({:.0} km/h) on {} ({} sleepers): {} steps of {:.3e} s ({:.4} s), wall {:.1} ms",
            preset,
            vehicle.speed,
            vehicle.speed * 3.6,
            a.track,
            track.n_sleepers(),
            p.n_steps(),
            p.dt(),
            p.duration(),
            wall.as_secs_f64() * 1e3
        );
        outln!(out,
            "# wheel 1 contact force {:.1}..{:.1} kN, wheel 2 {:.1}..{:.1} kN, loss of contact in {} steps",
            r.wheels[0].min_force / 1e3,
            r.wheels[0].max_force / 1e3,
            r.wheels[1].min_force / 1e3,
            r.wheels[1].max_force / 1e3,
            r.loss_of_contact_steps
        );
        outln!(
            out,
            "{:>7} {:>11} {:>10} {:>10} {:>10} {:>10} {:>10}",
            "sleeper",
            "k [MN/m]",
            "Fb [kN]",
            "d [mm]",
            "σ [kPa]",
            "Fpad [kN]",
            "Pdyn [kN]"
        );
        for (i, s) in r.sleepers.iter().enumerate() {
            outln!(
                out,
                "{:>7} {:>11.2} {:>10.3} {:>10.4} {:>10.2} {:>10.3} {:>10.3}",
                i + 1,
                track.stiffness[i] / 1e6,
                s.ballast_force / 1e3,
                s.deflection * 1e3,
                s.ballast_stress / 1e3,
                s.pad_force / 1e3,
                s.wheel_load / 1e3
            );
        }
    }
    // A closed pipe (e.g. `| head`) is not an error worth a panic.
    let mut so = std::io::stdout().lock();
    match so.write_all(out.as_bytes()).and_then(|_| so.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(e.into()),
        _ => Ok(()),
    }
}
