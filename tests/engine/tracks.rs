//! The packaged case-study stiffness files: regenerated bit for bit from their seeds, with
//! the published statistics (paper Table 4 and Table 5).

use tracksettle::track::cases::{self, CASE1, CASE2};
use tracksettle::track::{parse_stiffness_csv, Track};

fn check(spec: &cases::CaseSpec, path: &str) {
    let text = cases::file_text(spec);
    let full = format!("{}/{}", env!("CARGO_MANIFEST_DIR"), path);
    if std::env::var("TRACKSETTLE_WRITE_TRACKS").is_ok() {
        std::fs::write(&full, &text).unwrap();
    }
    let file = std::fs::read_to_string(&full).unwrap();
    assert_eq!(
        file, text,
        "{path} differs from its regeneration (seed {})",
        spec.seed
    );
}

#[test]
fn case_files_regenerate_bit_for_bit() {
    check(&CASE1, "data/tracks/case1.csv");
    check(&CASE2, "data/tracks/case2.csv");
}

#[test]
fn case1_statistics_match_table4() {
    let t = Track::case1();
    assert_eq!(t.n_sleepers(), 80);
    let (m, s) = cases::mean_sd(&t.stiffness);
    assert!((m - 109.7e6).abs() < 0.05e6, "mean {m}");
    assert!((s - 14.9e6).abs() < 0.05e6, "sd {s}");
    assert!(t.stiffness.iter().all(|&k| (60e6..=132e6).contains(&k)));
}

#[test]
fn case2_statistics_match_table5() {
    let t = Track::case2();
    assert_eq!(t.n_sleepers(), 197);
    let (m, s) = cases::mean_sd(&t.stiffness);
    assert!((m - 36.0e6).abs() < 0.05e6, "mean {m}");
    assert!((s - 22.1e6).abs() < 0.05e6, "sd {s}");
    assert!(t.stiffness.iter().all(|&k| k > 0.0));
}

#[test]
fn stiffness_file_errors_are_clear() {
    let e = parse_stiffness_csv("sleeper,stiffness\n1,1e8\n3,1e8\n", "x.csv")
        .unwrap_err()
        .to_string();
    assert!(e.contains("out of order"), "{e}");
    let e = parse_stiffness_csv("sleeper,stiffness\n1,-5\n2,1e8\n", "x.csv")
        .unwrap_err()
        .to_string();
    assert!(e.contains("> 0"), "{e}");
    let e = parse_stiffness_csv("a,b\n1,1\n", "x.csv")
        .unwrap_err()
        .to_string();
    assert!(e.contains("header"), "{e}");
    assert!(Track::from_file("/nonexistent/track.csv").is_err());
}
