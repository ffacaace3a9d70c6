//! The master driving the real FMU (built here by the project's packager for a small
//! 12-sleeper track): adaptive ΔN against fixed ΔN, a resumed run against an uninterrupted
//! one, bad values refused with their key, and an FMU built for a configuration's track.
//!
//! If the FMU cannot be built (the packager or the cdylib missing), each test says so and
//! returns without checking anything.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::time::Duration;

use tracksettle::master::config::Config;
use tracksettle::master::output::{read_history, read_sleepers, OutDir};
use tracksettle::master::runner::RunOptions;
use tracksettle::master::session;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn work() -> PathBuf {
    let d = root().join("target").join("master-tests");
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A 12-sleeper track: soft in the middle, stiffer at the ends (N/m per sleeper end).
/// Written once per test process (the tests run in parallel and read it).
fn small_track() -> PathBuf {
    static TRACK: OnceLock<PathBuf> = OnceLock::new();
    TRACK
        .get_or_init(|| {
            let p = work().join(format!("small12-{}.csv", std::process::id()));
            let mut s = String::from("# test track for tests/master_fmu.rs\nsleeper,stiffness\n");
            for i in 0..12 {
                let k = 110e6 - 35e6 * (-(((i as f64) - 5.5) / 2.5).powi(2)).exp();
                s.push_str(&format!("{},{k}\n", i + 1));
            }
            std::fs::write(&p, s).unwrap();
            p
        })
        .clone()
}

fn packager() -> PathBuf {
    PathBuf::from(env!("CARGO_BIN_EXE_tracksettle"))
}

/// The small-track FMU, built once per test process (None, with a message, if impossible).
fn small_fmu() -> Option<&'static PathBuf> {
    static FMU: OnceLock<Option<PathBuf>> = OnceLock::new();
    FMU.get_or_init(|| {
        // One fixed path, rebuilt by every test process (the packager writes it atomically),
        // so repeated runs do not pile up FMUs.
        let out = work().join("small12.fmu");
        match session::build_fmu(&packager(), &small_track(), &out) {
            Ok(()) => Some(out),
            Err(e) => {
                eprintln!("SKIPPED: the test FMU cannot be built: {e}");
                None
            }
        }
    })
    .as_ref()
}

fn config(law: &str, cycles: u64, schedule: &str, extra: &str) -> Config {
    let text = format!(
        r#"
        track = "{}"
        cycles = {cycles}
        [vehicle]
        preset = "class91"
        [law]
        name = "{law}"
        [schedule]
        {schedule}
        [output]
        plots = false
        {extra}
        "#,
        small_track().display()
    );
    Config::from_toml_str(&text, "test").unwrap()
}

fn out(name: &str) -> PathBuf {
    let d = work().join(format!("{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn opts(dir: &Path) -> RunOptions {
    let mut o = RunOptions::new(OutDir::create(dir).unwrap());
    o.progress = false;
    o.flush_interval = Duration::from_secs(3600);
    o
}

fn final_settlement(dir: &Path) -> Vec<f64> {
    let rows = read_sleepers(&dir.join("sleepers.csv")).unwrap();
    let n = rows.last().unwrap().n;
    rows.iter()
        .filter(|r| r.n == n)
        .map(|r| r.settlement)
        .collect()
}

#[test]
fn adaptive_matches_fixed_small_delta_n_with_fewer_passages() {
    let Some(fmu) = small_fmu() else { return };
    let cycles = 30_000;
    for law in ["semi-analytical", "sato"] {
        let fixed_dir = out(&format!("fixed-{law}"));
        let fixed = session::run(
            &config(law, cycles, "kind = \"fixed\"\ndeltaN = 100", ""),
            fmu,
            &opts(&fixed_dir),
        )
        .unwrap();
        assert_eq!(fixed.passages, 300);
        let ad_dir = out(&format!("adaptive-{law}"));
        let ad = session::run(
            &config(law, cycles, "kind = \"adaptive\"\nrtol = 2e-2", ""),
            fmu,
            &opts(&ad_dir),
        )
        .unwrap();
        assert!(ad.complete && fixed.complete);
        let (f, a) = (final_settlement(&fixed_dir), final_settlement(&ad_dir));
        let scale = f.iter().copied().fold(0.0, f64::max);
        assert!(scale > 0.0, "{law}: no settlement at all");
        for (i, (x, y)) in f.iter().zip(&a).enumerate() {
            assert!(
                (x - y).abs() <= 0.01 * scale,
                "{law}, sleeper {}: fixed {x:e} m, adaptive {y:e} m",
                i + 1
            );
        }
        assert!(
            (fixed.settlement_mean - ad.settlement_mean).abs() <= 0.01 * fixed.settlement_mean,
            "{law}: mean {} vs {}",
            fixed.settlement_mean,
            ad.settlement_mean
        );
        assert!(
            ad.passages_run * 3 < fixed.passages_run,
            "{law}: adaptive ran {} passages, fixed {}",
            ad.passages_run,
            fixed.passages_run
        );
    }
}

#[test]
fn resumed_run_equals_uninterrupted_one() {
    let Some(fmu) = small_fmu() else { return };
    for (k, schedule) in [
        "kind = \"fixed\"\ndeltaN = 1000",
        "kind = \"adaptive\"\nrtol = 5e-3",
    ]
    .iter()
    .enumerate()
    {
        let cfg = config("semi-analytical", 20_000, schedule, "saveAt = [5000]");
        let reference = out(&format!("uninterrupted{k}"));
        assert!(session::run(&cfg, fmu, &opts(&reference)).unwrap().complete);

        let dir = out(&format!("resumed{k}"));
        let mut o = opts(&dir);
        o.stop_after_steps = Some(4);
        let first = session::run(&cfg, fmu, &o).unwrap();
        assert!(!first.complete && first.cycles > 0.0);
        // A new FMU instance continues from the serialized FMU state in the checkpoint.
        let mut o = opts(&dir);
        o.resume = true;
        assert!(session::run(&cfg, fmu, &o).unwrap().complete);

        for f in ["history.csv", "sleepers.csv"] {
            let a = std::fs::read_to_string(reference.join(f)).unwrap();
            let b = std::fs::read_to_string(dir.join(f)).unwrap();
            assert_eq!(a, b, "{f} differs after a restart (schedule {k})");
        }
        assert!(read_history(&dir.join("history.csv")).unwrap().len() > 5);
    }
}

#[test]
fn bad_values_are_refused_with_their_key() {
    let Some(fmu) = small_fmu() else { return };
    let fixed = "kind = \"fixed\"\ndeltaN = 100";
    // A value the FMU refuses (speed must be positive): named by its configuration key.
    let cfg = config(
        "sato",
        1000,
        fixed,
        "[parameters]\n\"vehicle.primaryStiffness\" = -5.0",
    );
    let e = session::run(&cfg, fmu, &opts(&out("bad-value")))
        .unwrap_err()
        .to_string();
    assert!(e.contains("parameters.\"vehicle.primaryStiffness\""), "{e}");
    // A variable the FMU does not have.
    let cfg = config("sato", 1000, fixed, "[parameters]\n\"vehicle.wings\" = 2.0");
    let e = session::run(&cfg, fmu, &opts(&out("bad-name")))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("vehicle.wings") && e.contains("no variable"),
        "{e}"
    );
}

#[test]
fn a_configuration_for_another_track_gets_its_own_fmu() {
    let Some(fmu) = small_fmu() else { return };
    let other = work().join(format!("small7-{}.csv", std::process::id()));
    let mut s = String::from("sleeper,stiffness\n");
    for i in 0..7 {
        s.push_str(&format!("{},{}\n", i + 1, 80e6 + 5e6 * i as f64));
    }
    std::fs::write(&other, s).unwrap();
    let mut cfg = config("guerin", 1000, "kind = \"fixed\"\ndeltaN = 500", "");
    assert_eq!(
        session::resolve_fmu(&cfg, fmu, Some(&packager()), &work()).unwrap(),
        *fmu
    );
    cfg.track = Some(other.clone());
    // Without a packager: refused, naming the track.
    let e = session::resolve_fmu(&cfg, fmu, None, &out("nopackager"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("small7"), "{e}");
    let cache = out("cache");
    let built = session::resolve_fmu(&cfg, fmu, Some(&packager()), &cache).unwrap();
    assert_ne!(built, *fmu);
    assert!(session::fmu_has_track(&built, &other).unwrap());
    assert_eq!(session::fmu_stiffness(&built).unwrap().len(), 7);
    let dir = out("seven");
    let s = session::run(&cfg, &built, &opts(&dir)).unwrap();
    assert!(s.complete);
    assert_eq!(final_settlement(&dir).len(), 7);
    let _ = std::fs::remove_dir_all(&cache);
    let _ = std::fs::remove_file(&other);
}

#[test]
fn a_study_gives_the_same_results_on_one_thread_and_on_two() {
    let Some(fmu) = small_fmu() else { return };
    let cfgs = out("study-configs");
    std::fs::create_dir_all(&cfgs).unwrap();
    for (i, (law, vehicle)) in [
        ("sato", "class91"),
        ("semi-analytical", "freight"),
        ("guerin", "class91"),
    ]
    .iter()
    .enumerate()
    {
        let text = format!(
            "name = \"run {i}\"\ntrack = \"{}\"\ncycles = 20000\n[vehicle]\npreset = \"{vehicle}\"\n[law]\nname = \"{law}\"\n[schedule]\nkind = \"adaptive\"\n[output]\nsaveAt = [5000]\nplots = false\n",
            small_track().display()
        );
        std::fs::write(cfgs.join(format!("run{i}.toml")), text).unwrap();
    }
    let mut dirs = Vec::new();
    for threads in [1, 2] {
        let dir = out(&format!("study-{threads}"));
        let o = tracksettle::master::study::StudyOptions {
            case: "mini".into(),
            configs: cfgs.clone(),
            fmu: fmu.clone(),
            out: dir.clone(),
            threads,
            cycles: None,
            packager: Some(packager()),
            quiet: true,
            report_only: false,
            interrupt: None,
        };
        let report = tracksettle::master::study::run_study(&o).unwrap();
        assert_eq!(report.runs.len(), 3);
        dirs.push(dir);
    }
    for i in 0..3 {
        for f in ["history.csv", "sleepers.csv"] {
            let a = std::fs::read(dirs[0].join(format!("run{i}")).join(f)).unwrap();
            let b = std::fs::read(dirs[1].join(format!("run{i}")).join(f)).unwrap();
            assert_eq!(a, b, "run{i}/{f} differs between 1 and 2 threads");
        }
    }
}

#[test]
fn the_project_fmu_applies_delta_n_at_the_end_of_the_passage() {
    // The adaptive schedule runs a passage's dynamics once for both ΔN when splitting the
    // passage just before its end gives exactly what whole passages give (CONTRACT.md:
    // ΔN is applied at the end of the passage; steps may end mid-passage).
    let Some(fmu) = small_fmu() else { return };
    let cfg = config("sato", 10_000, "kind = \"adaptive\"", "");
    let (mut st, _) = session::open_fmu(&cfg, fmu).unwrap();
    assert!(
        st.check_split().unwrap(),
        "splitting a passage changed the result"
    );
}
