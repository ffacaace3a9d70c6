//! The master's outputs and restarts, on the analytic mock stepper (no FMU needed): files
//! are written as the run goes and always whole; an interrupted run keeps what it wrote;
//! a run continued from its checkpoint equals an uninterrupted one.

use std::path::{Path, PathBuf};
use std::time::Duration;

use tracksettle::master::config::Config;
use tracksettle::master::mock::MockStepper;
use tracksettle::master::output::{read_history, read_sleepers, FmuMeta, OutDir};
use tracksettle::master::runner::{run_loop, RunOptions};
use tracksettle::master::stepper::{Snapshot, Stepper};

fn tmpdir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("tracksettle-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn config(schedule: &str, cycles: u64, extra: &str) -> Config {
    let text = format!(
        r#"
        cycles = {cycles}
        [vehicle]
        preset = "class91"
        [law]
        name = "sato"
        [schedule]
        {schedule}
        [output]
        saveAt = [1000, 20000]
        plots = false
        {extra}
        "#
    );
    Config::from_toml_str(&text, "test").unwrap()
}

fn meta() -> FmuMeta {
    FmuMeta {
        path: "mock".into(),
        guid: "mock-guid".into(),
        model_name: "mock".into(),
        generation_tool: None,
    }
}

fn opts(dir: &Path) -> RunOptions {
    let mut o = RunOptions::new(OutDir::create(dir).unwrap());
    o.progress = false;
    o.flush_interval = Duration::ZERO;
    o
}

/// A stepper that, before every passage, reads the output files back from disk.
struct Watcher {
    inner: MockStepper,
    dir: PathBuf,
    rows_seen: Vec<usize>,
}

impl Stepper for Watcher {
    fn n_sleepers(&self) -> usize {
        self.inner.n_sleepers()
    }
    fn stiffness(&mut self) -> tracksettle::Result<Vec<f64>> {
        self.inner.stiffness()
    }
    fn passage(&mut self, dn: f64) -> tracksettle::Result<()> {
        let h = self.dir.join("history.csv");
        if h.exists() {
            // Whole: every line parses, N never decreases, the last line is complete.
            let text = std::fs::read_to_string(&h).unwrap();
            assert!(text.ends_with('\n'), "history.csv ends mid-line");
            let rows = read_history(&h).expect("history.csv always parses");
            assert!(rows.windows(2).all(|w| w[1].n > w[0].n));
            self.rows_seen.push(rows.len());
            let s: serde_json::Value = serde_json::from_str(
                &std::fs::read_to_string(self.dir.join("summary.json")).unwrap(),
            )
            .expect("summary.json always parses");
            assert_eq!(s["complete"], false);
            read_sleepers(&self.dir.join("sleepers.csv")).expect("sleepers.csv always parses");
        }
        self.inner.passage(dn)
    }
    fn save(&mut self, slot: usize) -> tracksettle::Result<()> {
        self.inner.save(slot)
    }
    fn restore(&mut self, slot: usize) -> tracksettle::Result<()> {
        self.inner.restore(slot)
    }
    fn settlement(&mut self, out: &mut [f64]) -> tracksettle::Result<()> {
        self.inner.settlement(out)
    }
    fn snapshot(&mut self) -> tracksettle::Result<Snapshot> {
        self.inner.snapshot()
    }
    fn serialize(&mut self) -> tracksettle::Result<Vec<u8>> {
        self.inner.serialize()
    }
    fn deserialize(&mut self, b: &[u8]) -> tracksettle::Result<()> {
        self.inner.deserialize(b)
    }
}

#[test]
fn outputs_are_written_incrementally_and_whole() {
    let dir = tmpdir("incremental");
    let cfg = config("kind = \"fixed\"\ndeltaN = 1000", 30_000, "");
    let mut w = Watcher {
        inner: MockStepper::example(6),
        dir: dir.clone(),
        rows_seen: Vec::new(),
    };
    let s = run_loop(&mut w, &cfg, &meta(), &opts(&dir)).unwrap();
    assert!(s.complete);
    // The history on disk grew while the run went on (one row per step here).
    assert_eq!(w.rows_seen.first(), Some(&1));
    assert_eq!(w.rows_seen.last(), Some(&30));
    assert!(w.rows_seen.windows(2).all(|p| p[1] == p[0] + 1));
    let rows = read_history(&dir.join("history.csv")).unwrap();
    assert_eq!(rows.len(), 31);
    assert_eq!(rows.last().unwrap().n, 30_000.0);
    // Every sleeper at each save point (1000, 20000) and the end.
    let sl = read_sleepers(&dir.join("sleepers.csv")).unwrap();
    assert_eq!(sl.len(), 3 * 6);
    assert_eq!(sl[0].n, 1000.0);
    assert_eq!(sl.last().unwrap().n, 30_000.0);
    // No temporary files left behind.
    for e in std::fs::read_dir(&dir).unwrap() {
        let name = e.unwrap().file_name().to_string_lossy().into_owned();
        assert!(!name.starts_with('.'), "left over: {name}");
    }
}

#[test]
fn interrupted_run_keeps_what_it_wrote() {
    let dir = tmpdir("interrupted");
    let cfg = config("kind = \"fixed\"\ndeltaN = 1000", 30_000, "");
    let mut m = MockStepper::example(6);
    m.fail_after = Some(12);
    let e = run_loop(&mut m, &cfg, &meta(), &opts(&dir)).unwrap_err();
    assert!(e.to_string().contains("interrupted"), "{e}");
    let rows = read_history(&dir.join("history.csv")).unwrap();
    assert_eq!(
        rows.len(),
        13,
        "the initial row and the 12 passages that completed"
    );
    assert_eq!(rows.last().unwrap().n, 12_000.0);
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["complete"], false);
    assert_eq!(s["cycles"], 12_000.0);
}

fn uninterrupted(schedule: &str, name: &str) -> Vec<u8> {
    let dir = tmpdir(name);
    let cfg = config(schedule, 50_000, "checkpointEvery = 3");
    let mut m = MockStepper::example(6);
    let s = run_loop(&mut m, &cfg, &meta(), &opts(&dir)).unwrap();
    assert!(s.complete);
    std::fs::read(dir.join("history.csv")).unwrap()
}

#[test]
fn resumed_run_equals_uninterrupted_one() {
    for (k, schedule) in [
        "kind = \"fixed\"\ndeltaN = 2000",
        "kind = \"adaptive\"\nrtol = 1e-3",
    ]
    .iter()
    .enumerate()
    {
        let reference = uninterrupted(schedule, &format!("ref{k}"));
        let cfg = config(schedule, 50_000, "checkpointEvery = 3");

        // (a) A controlled stop after 5 steps, then --resume in a new process (new stepper).
        let dir = tmpdir(&format!("stop{k}"));
        let mut o = opts(&dir);
        o.stop_after_steps = Some(5);
        let s = run_loop(&mut MockStepper::example(6), &cfg, &meta(), &o).unwrap();
        assert!(!s.complete);
        let mut o = opts(&dir);
        o.resume = true;
        let s = run_loop(&mut MockStepper::example(6), &cfg, &meta(), &o).unwrap();
        assert!(s.complete);
        assert_eq!(
            std::fs::read(dir.join("history.csv")).unwrap(),
            reference,
            "schedule {k}, stop"
        );

        // (b) A crash between checkpoints: resume from the last one, recompute the rest.
        let dir = tmpdir(&format!("crash{k}"));
        let mut m = MockStepper::example(6);
        m.fail_after = Some(17);
        assert!(run_loop(&mut m, &cfg, &meta(), &opts(&dir)).is_err());
        let mut o = opts(&dir);
        o.resume = true;
        let s = run_loop(&mut MockStepper::example(6), &cfg, &meta(), &o).unwrap();
        assert!(s.complete);
        assert_eq!(
            std::fs::read(dir.join("history.csv")).unwrap(),
            reference,
            "schedule {k}, crash"
        );
    }
}

#[test]
fn resume_refuses_a_checkpoint_of_another_fmu() {
    let dir = tmpdir("guid");
    let cfg = config("kind = \"fixed\"\ndeltaN = 1000", 30_000, "");
    let mut o = opts(&dir);
    o.stop_after_steps = Some(2);
    run_loop(&mut MockStepper::example(3), &cfg, &meta(), &o).unwrap();
    let mut other = meta();
    other.guid = "another".into();
    let mut o = opts(&dir);
    o.resume = true;
    let e = run_loop(&mut MockStepper::example(3), &cfg, &other, &o).unwrap_err();
    assert!(e.to_string().contains("GUID"), "{e}");
}

#[test]
fn run_away_settlement_ends_the_run_as_a_track_failure() {
    let dir = tmpdir("runaway");
    let cfg = config("kind = \"fixed\"\ndeltaN = 1000", 30_000, "");
    let mut cfg = cfg;
    cfg.max_settlement = Some(1e-4);
    let mut m = MockStepper::example(6);
    let s = run_loop(&mut m, &cfg, &meta(), &opts(&dir)).unwrap();
    assert!(!s.complete);
    let f = s.failure.expect("a failure is reported");
    assert!(
        f.contains("maxSettlement") && f.contains("track failure"),
        "{f}"
    );
    let rows = read_history(&dir.join("history.csv")).unwrap();
    let last = rows.last().unwrap();
    assert!(last.max > 1e-4 && last.n < 30_000.0);
    assert!(
        rows[rows.len() - 2].max <= 1e-4,
        "stopped at the first step beyond the limit"
    );
    // Every sleeper recorded where the run stopped.
    let sl = read_sleepers(&dir.join("sleepers.csv")).unwrap();
    assert_eq!(sl.last().unwrap().n, last.n);
}

#[test]
fn resume_refuses_a_checkpoint_of_another_configuration() {
    let dir = tmpdir("othercfg");
    let cfg = config("kind = \"fixed\"\ndeltaN = 1000", 30_000, "");
    let mut o = opts(&dir);
    o.stop_after_steps = Some(2);
    run_loop(&mut MockStepper::example(3), &cfg, &meta(), &o).unwrap();
    let other = config("kind = \"fixed\"\ndeltaN = 500", 30_000, "");
    let mut o = opts(&dir);
    o.resume = true;
    let e = run_loop(&mut MockStepper::example(3), &other, &meta(), &o).unwrap_err();
    assert!(e.to_string().contains("different configuration"), "{e}");
    // The right one continues.
    assert!(
        run_loop(&mut MockStepper::example(3), &cfg, &meta(), &o)
            .unwrap()
            .complete
    );
}

/// Every single-bit flip (over a sample of positions spread across the whole file: header,
/// rows, schedule, stepper state, trailer), trailing bytes and a truncation are refused on
/// resume with one line naming the file and saying it is corrupt or truncated.
#[test]
fn resume_refuses_a_corrupted_padded_or_truncated_checkpoint() {
    let dir = tmpdir("corrupt");
    let cfg = config("kind = \"fixed\"\ndeltaN = 1000", 30_000, "");
    let mut o = opts(&dir);
    o.stop_after_steps = Some(4);
    run_loop(&mut MockStepper::example(3), &cfg, &meta(), &o).unwrap();
    let out = OutDir::create(&dir).unwrap();
    let path = out.checkpoint();
    let good = std::fs::read(&path).unwrap();
    out.read_checkpoint().expect("the intact checkpoint reads");
    let refused = |bytes: &[u8], what: &str| {
        std::fs::write(&path, bytes).unwrap();
        let e = out
            .read_checkpoint()
            .expect_err(&format!("{what}: accepted"))
            .to_string();
        assert!(!e.contains('\n'), "{what}: {e}");
        assert!(e.contains(&path.display().to_string()), "{what}: {e}");
        assert!(
            e.contains("corrupt") || e.contains("truncated"),
            "{what}: {e}"
        );
    };
    let step = (good.len() / 61).max(1);
    let positions: Vec<usize> = (0..good.len())
        .step_by(step)
        .chain([good.len() - 1])
        .collect();
    for &at in &positions {
        for bit in 0..8 {
            let mut b = good.clone();
            b[at] ^= 1 << bit;
            refused(&b, &format!("bit {bit} of byte {at}/{}", good.len()));
        }
    }
    for junk in [&b"\0"[..], b"junk", &[0u8; 64]] {
        let mut b = good.clone();
        b.extend_from_slice(junk);
        refused(&b, &format!("{} trailing bytes", junk.len()));
    }
    for cut in [1, 4, good.len() / 2, good.len() - 1] {
        refused(&good[..good.len() - cut], &format!("{cut} bytes cut"));
    }
    refused(b"", "an empty file");
    // The intact one still continues the run.
    std::fs::write(&path, &good).unwrap();
    let mut o = opts(&dir);
    o.resume = true;
    assert!(
        run_loop(&mut MockStepper::example(3), &cfg, &meta(), &o)
            .unwrap()
            .complete
    );
}

#[test]
fn a_discarded_passage_ends_the_run_with_every_sleeper_at_the_last_good_n() {
    let dir = tmpdir("discard");
    // Save points at 1000 and 20000: the failure at 5000 falls between them.
    let cfg = config("kind = \"fixed\"\ndeltaN = 1000", 30_000, "");
    let mut m = MockStepper::example(6);
    m.law_fails = Some((5000.0, 2));
    let s = run_loop(&mut m, &cfg, &meta(), &opts(&dir)).unwrap();
    assert!(!s.complete);
    assert_eq!(s.cycles, 5000.0);
    assert_eq!(s.failed_sleepers, vec![2]);
    // In plain words: which sleeper, which law, what to try; the FMU's words kept apart.
    let f = s.failure.as_deref().unwrap();
    for part in [
        "track failure after N = 5000",
        "Sato",
        "sleeper 2",
        "Try:",
        "feedbackMode",
    ] {
        assert!(f.contains(part), "{part:?} missing in: {f}");
    }
    assert!(
        !f.contains("fmi2"),
        "no FMI words in the plain message: {f}"
    );
    assert!(s.failure_detail.as_deref().unwrap().contains("fmi2Discard"));
    // Every sleeper at the last good N, after the save point before it.
    let sl = read_sleepers(&dir.join("sleepers.csv")).unwrap();
    let at: Vec<_> = sl.iter().filter(|r| r.n == 5000.0).collect();
    assert_eq!(at.len(), 6, "{sl:?}");
    assert_eq!(sl.iter().filter(|r| r.n == 1000.0).count(), 6);
    for (r, i) in at.iter().zip(0..) {
        assert_eq!(r.sleeper, i + 1);
        assert!((r.settlement - m.exact(i, 5000.0)).abs() < 0.05 * m.exact(i, 5000.0));
    }
    // summary.json says the same, and names the sleeper.
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(j["failedSleepers"], serde_json::json!([2]));
    assert_eq!(j["complete"], false);
}

#[test]
fn summary_json_has_unit_suffixed_keys_and_the_warnings_once() {
    let dir = tmpdir("units");
    let cfg = config("kind = \"fixed\"\ndeltaN = 1000", 20_000, "");
    let mut m = MockStepper::example(4);
    m.warnings = vec!["fmi2DoStep: 2 sleeper(s) lie outside the validity range of settlement law Sato (see sleeper[i].outOfRange): sleeper[1], sleeper[4]".into()];
    let s = run_loop(&mut m, &cfg, &meta(), &opts(&dir)).unwrap();
    assert!(s.complete && s.failure.is_none());
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    for (old, new) in [
        ("settlementMean", "settlementMean_m"),
        ("settlementMax", "settlementMax_m"),
        ("settlementStd", "settlementStd_m"),
        ("forcePeakMax", "forcePeakMax_N"),
    ] {
        assert!(j[new].as_f64().unwrap() > 0.0, "{new}");
        assert_eq!(j[old], j[new], "{old} and {new}");
    }
    assert_eq!(j["warnings"].as_array().unwrap().len(), 1);
    assert_eq!(j["outOfRangeSleepers"], serde_json::json!([1, 4]));
}

#[test]
fn comparison_md_keeps_a_failure_whole_and_explains_its_columns() {
    let dir = tmpdir("comparison");
    let cfg = config("kind = \"fixed\"\ndeltaN = 1000", 30_000, "");
    let mut m = MockStepper::example(6);
    m.law_fails = Some((5000.0, 2));
    let summary = run_loop(&mut m, &cfg, &meta(), &opts(&dir)).unwrap();
    let failure = summary.failure.clone().unwrap();
    assert!(failure.chars().count() > 160, "a message the old table cut");
    let run = tracksettle::master::study::StudyRun {
        config: cfg,
        dir: dir.clone(),
        history: read_history(&dir.join("history.csv")).unwrap(),
        summary,
    };
    let md = tracksettle::master::study::comparison("checks", &[run], &[], 1.0, 1);
    let row = md.lines().find(|l| l.starts_with("| Class 91 |")).unwrap();
    assert!(
        row.ends_with("| track failure after N = 5000 at sleeper 2 (note 1) |"),
        "{row}"
    );
    assert!(md.contains(&format!("1. {failure}")), "{md}");
    assert!(md.contains("(run): passages simulated in all"), "{md}");
    assert!(md.contains("steps: accepted ΔN steps"), "{md}");
}

/// The case-1 comparison says "Class 91 above freight" only for a resolved difference: noise
/// below 0.01 mm and a margin under 10 % are "not significant", a clear reverse is a no.
#[test]
fn comparison_md_calls_class91_above_freight_only_beyond_the_noise() {
    use tracksettle::master::config::{LawName, VehiclePreset};
    use tracksettle::master::study::{comparison, StudyRun};
    let dir = tmpdir("comparison-above");
    let cfg = config("kind = \"fixed\"\ndeltaN = 1000", 20_000, "");
    let mut m = MockStepper::example(6);
    let summary = run_loop(&mut m, &cfg, &meta(), &opts(&dir)).unwrap();
    let run = |preset, mean: f64| {
        let mut config = cfg.clone();
        config.vehicle.preset = preset;
        config.law.name = LawName::Sato;
        let mut history = read_history(&dir.join("history.csv")).unwrap();
        for r in &mut history {
            r.mean = mean;
        }
        StudyRun {
            config,
            dir: dir.clone(),
            history,
            summary: summary.clone(),
        }
    };
    for (class91, freight, verdict) in [
        (3.3e-7, 4.2e-8, "not significant"),
        (1.05e-3, 1.0e-3, "not significant"),
        (1.2e-3, 1.0e-3, "yes"),
        (1.0e-3, 1.2e-3, "**no**"),
    ] {
        let runs = [
            run(VehiclePreset::Class91, class91),
            run(VehiclePreset::Freight, freight),
        ];
        let md = comparison("case1", &runs, &[], 1.0, 1);
        let row = md
            .lines()
            .find(|l| l.starts_with("| Class 91 above freight at site 1 (Sato) |"))
            .unwrap_or_else(|| panic!("no row in:\n{md}"));
        assert!(
            row.ends_with(&format!("| {verdict} |")),
            "{class91} against {freight}: {row}"
        );
        assert!(md.contains("with both at or above 0.01 mm"), "{md}");
    }
}
