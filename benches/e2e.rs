//! End to end: case study 1, Class 91, semi-analytical law, 500 000 cycles through the FMU
//! (`fmu/TrackSettlement.fmu`, built by `scripts/build-fmu`), with fixed ΔN = 1000 (the
//! paper's scheme) and with adaptive ΔN; then the FMI overhead: the same passages run
//! through the FMU by the master against the engine called natively (`crate::model`).
//!
//! `cargo bench --bench e2e` prints the figures (a plain timed main, harness = false).
//! Targets (issue 5): adaptive under 10 s on the 2-core machine; FMI overhead under 5 %.

use std::path::{Path, PathBuf};
use std::time::Instant;

use tracksettle::fmi2::package::FmuConfig;
use tracksettle::master::config::Config;
use tracksettle::master::output::OutDir;
use tracksettle::master::runner::RunOptions;
use tracksettle::master::session;
use tracksettle::master::stepper::Stepper;
use tracksettle::model::{law_from_number, Model};

/// CPU time of this thread [s]: unlike wall time, not inflated when other processes share
/// the cores (this machine has 2 and other builds run on it).
fn thread_cpu() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes into the timespec we own.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn run(name: &str, fmu: &Path) -> (f64, tracksettle::master::output::Summary) {
    let cfg = Config::from_file(&root().join(format!("configs/checks/{name}.toml")))
        .expect("configuration");
    let out = root().join("target/bench-e2e").join(name);
    let _ = std::fs::remove_dir_all(&out);
    let mut opts = RunOptions::new(OutDir::create(&out).expect("output directory"));
    opts.progress = false;
    let fmu = session::resolve_fmu(&cfg, fmu, None, &out).expect("the FMU carries case study 1");
    let t = Instant::now();
    let s = session::run(&cfg, &fmu, &opts).expect("run");
    (t.elapsed().as_secs_f64(), s)
}

/// Seconds per passage through the FMU (as the master drives it: set ΔN, fmi2DoStep, read
/// every output) and natively (the same model, parameters and passages, no FMI): the
/// fastest of `rounds` alternating rounds of `passages` passages each, so that the two
/// sides see the same machine load.
fn overhead(fmu: &Path, passages: usize, rounds: usize) -> (f64, f64) {
    // Returns thread CPU seconds per passage (FMU, native).
    let cfg = Config::from_file(&root().join("configs/checks/case1-class91-semi-fixed1000.toml"))
        .unwrap();
    let (mut st, _) = session::open_fmu(&cfg, fmu).expect("FMU");
    // The same parameters the FMU was packaged with (its resources/model.json), with the
    // configuration's vehicle and law as the master set them.
    let mut params = FmuConfig::load(&st.info.resources)
        .expect("model.json")
        .params;
    // The configuration runs the Class 91 preset without overrides.
    assert_eq!(
        cfg.vehicle.preset,
        tracksettle::master::config::VehiclePreset::Class91
    );
    params.vehicle =
        tracksettle::vehicle::VehicleParams::preset(tracksettle::vehicle::VehiclePreset::Class91);
    params.law = law_from_number(i64::from(cfg.law.name.code())).unwrap();
    let mut m = Model::new(params);
    m.initialize(0.0).unwrap();
    let d = m.passage_duration().unwrap();
    // (wall, thread CPU) per passage, the fastest round of each.
    let (mut w_fmu, mut w_native) = (f64::INFINITY, f64::INFINITY);
    let (mut c_fmu, mut c_native) = (f64::INFINITY, f64::INFINITY);
    let mut k = 0;
    for _ in 0..rounds {
        let (t, c) = (Instant::now(), thread_cpu());
        for _ in 0..passages {
            st.passage(1000.0).unwrap();
            std::hint::black_box(st.snapshot().unwrap());
        }
        w_fmu = w_fmu.min(t.elapsed().as_secs_f64() / passages as f64);
        c_fmu = c_fmu.min((thread_cpu() - c) / passages as f64);
        let (t, c) = (Instant::now(), thread_cpu());
        for _ in 0..passages {
            k += 1;
            m.inputs_mut().cycles_per_passage = 1000.0;
            m.advance_to(k as f64 * d).unwrap();
            std::hint::black_box(m.stats());
        }
        w_native = w_native.min(t.elapsed().as_secs_f64() / passages as f64);
        c_native = c_native.min((thread_cpu() - c) / passages as f64);
    }
    let fmu_mean = st.snapshot().unwrap().mean;
    let native_mean = m.stats().mean;
    let rel = ((fmu_mean - native_mean) / native_mean).abs();
    println!(
        "  after {k} passages each, natively and through the FMU: mean settlement {native_mean:e} vs {fmu_mean:e} m (rel. diff {rel:.1e})"
    );
    println!(
        "  wall time per passage (fastest round): {w_fmu:.4} s through the FMU, {w_native:.4} s natively: {:+.2} %",
        100.0 * (w_fmu / w_native - 1.0)
    );
    (c_fmu, c_native)
}

fn main() {
    let fmu = root().join("fmu/TrackSettlement.fmu");
    if !fmu.exists() {
        eprintln!(
            "e2e: {} is missing: run scripts/build-fmu first",
            fmu.display()
        );
        std::process::exit(1);
    }
    println!(
        "e2e: case study 1, Class 91, semi-analytical, 500 000 cycles, FMU {}",
        fmu.display()
    );
    let (t_fixed, fixed) = run("case1-class91-semi-fixed1000", &fmu);
    println!(
        "  fixed ΔN = 1000: {t_fixed:.2} s wall, {} passages, mean {:.6} mm, max {:.6} mm",
        fixed.passages_run,
        fixed.settlement_mean * 1e3,
        fixed.settlement_max * 1e3
    );
    let (t_ad, ad) = run("case1-class91-semi-adaptive", &fmu);
    println!(
        "  adaptive ΔN:     {t_ad:.2} s wall, {} passages run ({} steps, {} rejected), mean {:.6} mm, max {:.6} mm",
        ad.passages_run,
        ad.steps,
        ad.rejected_steps,
        ad.settlement_mean * 1e3,
        ad.settlement_max * 1e3
    );
    println!(
        "  adaptive against fixed ΔN = 1000: mean {:+.3} %, max {:+.3} %; {:.1}× faster (target: adaptive under 10 s: {})",
        100.0 * (ad.settlement_mean / fixed.settlement_mean - 1.0),
        100.0 * (ad.settlement_max / fixed.settlement_max - 1.0),
        t_fixed / t_ad,
        if t_ad < 10.0 { "met" } else { "NOT met" }
    );
    let (k, rounds) = (20, 8);
    let (t_fmu, t_native) = overhead(&fmu, k, rounds);
    println!(
        "  FMI overhead (thread CPU time, fastest of {rounds} rounds of {k} passages): {:.4} s/passage through the FMU, {:.4} s natively: {:+.2} % (target under 5 %: {})",
        t_fmu,
        t_native,
        100.0 * (t_fmu / t_native - 1.0),
        if t_fmu / t_native - 1.0 < 0.05 { "met" } else { "NOT met" }
    );
}
