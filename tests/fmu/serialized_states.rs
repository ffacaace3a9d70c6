//! Serialized FMU states: a round trip is bit for bit in the same instance, in a
//! fresh one and in other processes (this test binary re-runs itself as a writer and as a
//! reader process, exchanging bytes through a temporary file); every truncation, every
//! single-bit flip, other versions and a corrupted payload behind a valid checksum are
//! refused with a message (or, for the last, decode to a state that restores cleanly) and
//! never crash the instance.

use crate::fmi_common;

use std::path::{Path, PathBuf};
use std::process::Command;

use fmi_common::*;
use tracksettle::fmi2::api::*;
use tracksettle::fmi2::ffi::*;
use tracksettle::fmi2::machine::State;
use tracksettle::fmi2::snapshot::HEADER_LEN;
use tracksettle::fmi2::vars::fnv1a64;

const ROLE: &str = "TRACKSETTLE_HARDENING_ROLE";
const DIR: &str = "TRACKSETTLE_HARDENING_DIR";
/// This test's name as the harness knows it (module path within the test binary).
const TEST: &str = "serialized_states::serialized_state_continues_bit_for_bit_in_other_processes";

/// Outputs compared bit for bit after the continuation.
fn outputs(f: &Fmu) -> Vec<f64> {
    let mut v = f.sleepers("settlement");
    v.extend(f.sleepers("forcePeak"));
    v.extend(f.sleepers("deflectionPeak"));
    v.push(f.real("wheel[1].contactForce"));
    v.push(f.real("wheel[2].contactForce"));
    v.push(f.real("cycles"));
    v
}

fn write_f64s(path: &Path, v: &[f64]) {
    let bytes: Vec<u8> = v.iter().flat_map(|x| x.to_le_bytes()).collect();
    std::fs::write(path, bytes).unwrap();
}

fn read_f64s(path: &Path) -> Vec<f64> {
    std::fs::read(path)
        .unwrap()
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect()
}

/// Writer: run 1.4 passages, save and serialize, run 1.6 more, record the outputs.
fn writer(dir: &Path) {
    let f = Fmu::small("ser-writer");
    f.init();
    assert_eq!(f.set_real("cyclesPerPassage", 2500.0), Fmi2Status::OK);
    let d = f.real("passageDuration");
    assert_eq!(f.step(0.0, 1.4 * d), Fmi2Status::OK);
    let s = f.get_state();
    std::fs::write(dir.join("state.bin"), f.serialize(s)).unwrap();
    std::fs::write(dir.join("d"), d.to_le_bytes()).unwrap();
    assert_eq!(f.step(1.4 * d, 1.6 * d), Fmi2Status::OK);
    write_f64s(&dir.join("writer.out"), &outputs(&f));
}

/// Reader: a fresh instance restores the bytes, continues, records; serializes again.
fn reader(dir: &Path) {
    let bytes = std::fs::read(dir.join("state.bin")).unwrap();
    let d = f64::from_le_bytes(std::fs::read(dir.join("d")).unwrap().try_into().unwrap());
    let g = Fmu::small("ser-reader");
    let s = g
        .deserialize(&bytes)
        .expect("the reader accepts the writer's bytes");
    assert_eq!(
        unsafe { fmi2SetFMUstate(g.c, s) },
        Fmi2Status::OK,
        "{:?}",
        g.messages()
    );
    assert_eq!(g.state(), State::StepComplete);
    std::fs::write(dir.join("reader.bin"), g.serialize(s)).unwrap();
    assert_eq!(g.step(1.4 * d, 1.6 * d), Fmi2Status::OK);
    write_f64s(&dir.join("reader.out"), &outputs(&g));
}

fn spawn(role: &str, dir: &Path) {
    let out = Command::new(std::env::current_exe().unwrap())
        .args(["--exact", TEST, "--nocapture", "--test-threads", "1"])
        .env(ROLE, role)
        .env(DIR, dir)
        .output()
        .expect("spawn the test binary");
    assert!(
        out.status.success(),
        "{role} process failed: {}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn serialized_state_continues_bit_for_bit_in_other_processes() {
    if let Ok(role) = std::env::var(ROLE) {
        let dir = PathBuf::from(std::env::var(DIR).unwrap());
        match role.as_str() {
            "writer" => writer(&dir),
            "reader" => reader(&dir),
            other => panic!("unknown role {other}"),
        }
        return;
    }
    let dir = std::env::temp_dir().join(format!("tracksettle-hard-ser-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    spawn("writer", &dir);
    spawn("reader", &dir);
    let want = read_f64s(&dir.join("writer.out"));
    assert_bits_eq(
        &read_f64s(&dir.join("reader.out")),
        &want,
        "reader vs writer",
    );
    let bytes = std::fs::read(dir.join("state.bin")).unwrap();
    assert_eq!(
        std::fs::read(dir.join("reader.bin")).unwrap(),
        bytes,
        "re-serialized in the reader process: the same bytes"
    );
    // And in this (third) process, in one instance that also ran on before restoring.
    let d = f64::from_le_bytes(std::fs::read(dir.join("d")).unwrap().try_into().unwrap());
    let h = Fmu::small("ser-third");
    h.init();
    assert_eq!(h.step(0.0, 2.0 * d), Fmi2Status::OK);
    let s = h.deserialize(&bytes).unwrap();
    assert_eq!(unsafe { fmi2SetFMUstate(h.c, s) }, Fmi2Status::OK);
    assert_eq!(h.step(1.4 * d, 1.6 * d), Fmi2Status::OK);
    assert_bits_eq(&outputs(&h), &want, "third process");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn round_trip_in_the_same_instance_is_bit_for_bit() {
    let f = Fmu::small("ser-same");
    f.init();
    let d = f.real("passageDuration");
    assert_eq!(f.step(0.0, 0.7 * d), Fmi2Status::OK);
    let s = f.get_state();
    let bytes = f.serialize(s);
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut { s }) }, Fmi2Status::OK);
    assert_eq!(f.step(0.7 * d, 2.0 * d), Fmi2Status::OK);
    let want = outputs(&f);
    // Deserialize into the same instance, go back, run the same steps again.
    let s = f.deserialize(&bytes).unwrap();
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, Fmi2Status::OK);
    assert_eq!(f.integer("passages"), 0);
    assert_eq!(f.step(0.7 * d, 2.0 * d), Fmi2Status::OK);
    assert_bits_eq(&outputs(&f), &want, "same instance");
    assert_eq!(
        f.serialize(s),
        bytes,
        "the restored state serializes to the same bytes"
    );
    // States of every machine state round-trip: Instantiated and InitializationMode too.
    let g = Fmu::small("ser-inst");
    let s0 = g.get_state();
    let b0 = g.serialize(s0);
    assert_eq!(g.setup(0.0), Fmi2Status::OK);
    assert_eq!(g.enter(), Fmi2Status::OK);
    let s1 = g.get_state();
    let b1 = g.serialize(s1);
    g.init_from_init_mode();
    let r0 = g.deserialize(&b0).unwrap();
    assert_eq!(unsafe { fmi2SetFMUstate(g.c, r0) }, Fmi2Status::OK);
    assert_eq!(g.state(), State::Instantiated);
    let r1 = g.deserialize(&b1).unwrap();
    assert_eq!(unsafe { fmi2SetFMUstate(g.c, r1) }, Fmi2Status::OK);
    assert_eq!(g.state(), State::InitializationMode);
    assert_eq!(g.exit(), Fmi2Status::OK);
    assert_eq!(g.step(0.0, d), Fmi2Status::OK);
}

trait InitMode {
    fn init_from_init_mode(&self);
}

impl InitMode for Fmu {
    fn init_from_init_mode(&self) {
        assert_eq!(self.exit(), Fmi2Status::OK);
    }
}

/// `bytes` with the payload checksum recomputed (so the payload decoder itself is tested).
fn with_valid_checksum(mut bytes: Vec<u8>) -> Vec<u8> {
    let sum = fnv1a64(&bytes[HEADER_LEN..], 0xcbf2_9ce4_8422_2325);
    bytes[28..36].copy_from_slice(&sum.to_le_bytes());
    bytes
}

#[test]
fn every_truncation_flip_and_version_is_refused_with_a_message() {
    let f = Fmu::small("ser-corrupt");
    f.init();
    let d = f.real("passageDuration");
    assert_eq!(f.step(0.0, 1.2 * d), Fmi2Status::OK);
    let s = f.get_state();
    let bytes = f.serialize(s);
    let refused = |b: &[u8], why: &str| {
        f.clear();
        let mut out: fmi2FMUstate = std::ptr::null_mut();
        let st = unsafe {
            fmi2DeSerializeFMUstate(f.c, b.as_ptr() as *const fmi2Byte, b.len(), &mut out)
        };
        assert_eq!(st, Fmi2Status::Error, "{why}");
        assert!(out.is_null(), "{why}: no state is handed out");
        assert!(
            f.logged(&["fmi2DeSerializeFMUstate", "refused"]),
            "{why}: {:?}",
            f.messages()
        );
    };
    // Every truncation.
    for n in 0..bytes.len() {
        refused(&bytes[..n], &format!("truncated to {n} bytes"));
    }
    // Padding.
    let mut padded = bytes.clone();
    padded.push(0);
    refused(&padded, "padded");
    // Every single-bit flip in the header and a sample across the payload.
    let positions: Vec<usize> = (0..HEADER_LEN)
        .chain((HEADER_LEN..bytes.len()).step_by(7))
        .collect();
    for &i in &positions {
        for bit in 0..8 {
            let mut b = bytes.clone();
            b[i] ^= 1 << bit;
            refused(&b, &format!("bit {bit} of byte {i} flipped"));
        }
    }
    // Other versions.
    for v in [0u32, 2, 7, u32::MAX] {
        let mut b = bytes.clone();
        b[8..12].copy_from_slice(&v.to_le_bytes());
        f.clear();
        refused(&b, &format!("version {v}"));
        assert!(f.logged(&[&format!("format version {v}")]));
    }
    // A payload corrupted behind a valid checksum: refused by the decoder, or (when the
    // flip lands in a number) a state that restores without crashing the instance.
    let mut decoded = 0;
    let mut refused_payload = 0;
    let mut stepped = 0;
    let mut panics = Vec::new();
    for i in (HEADER_LEN..bytes.len()).step_by(3) {
        let mut b = bytes.clone();
        b[i] ^= 0xa5;
        let b = with_valid_checksum(b);
        f.clear();
        match f.deserialize(&b) {
            Ok(s) => {
                decoded += 1;
                let st = unsafe { fmi2SetFMUstate(f.c, s) };
                assert!(matches!(st, Fmi2Status::OK | Fmi2Status::Error), "{st:?}");
                if st == Fmi2Status::OK && f.state() == State::StepComplete && decoded % 10 == 0 {
                    // Step on from whatever was restored: a status, never a caught panic.
                    let t =
                        unsafe { (*(f.c as *const tracksettle::fmi2::instance::Instance)).time };
                    let st = f.step(t, 0.3 * d);
                    stepped += 1;
                    if f.logged(&["internal error"]) {
                        panics.push(format!("byte {i}: {st:?}: {:?}", f.messages()));
                    }
                }
                let mut s = s;
                assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s) }, Fmi2Status::OK);
                // Whatever it held, Reset and the original bytes bring the instance back.
                assert_eq!(unsafe { fmi2Reset(f.c) }, Fmi2Status::OK);
            }
            Err(m) => {
                refused_payload += 1;
                assert!(m.join(" ").contains("refused"), "{m:?}");
            }
        }
    }
    eprintln!(
        "payload corruption behind a valid checksum: {refused_payload} refused, {decoded} decoded, {stepped} stepped on"
    );
    assert!(refused_payload > 0);
    assert!(stepped > 100, "{stepped}");
    assert!(
        panics.is_empty(),
        "{} caught panics, e.g. {:?}",
        panics.len(),
        &panics[..panics.len().min(3)]
    );
    // The instance still works with the original bytes.
    let good = f.deserialize(&bytes).unwrap();
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, good) }, Fmi2Status::OK);
    assert_eq!(f.step(1.2 * d, d), Fmi2Status::OK, "{:?}", f.messages());
}

/// An edit of decoded state data.
type Forge = fn(&mut tracksettle::fmi2::snapshot::FmuStateData);

#[test]
fn a_decodable_state_with_insane_values_is_refused() {
    // Bytes with a valid header and checksum whose payload holds values the FMU never
    // saves (as a forged or otherwise damaged file could): refused, naming what is wrong.
    use tracksettle::fmi2::snapshot;
    let f = Fmu::small("ser-insane");
    let (bytes, good) = f.mid_passage_state();
    let cases: [(&str, Forge); 4] = [
        ("vehicle.axleLoad", |d| {
            d.model.params.vehicle.axle_load = f64::NAN
        }),
        ("track.sleeperSpacing", |d| {
            d.model.params.track.params.sleeper_spacing = -0.6
        }),
        ("non-finite", |d| {
            d.model.progress.settlement[1] = f64::INFINITY
        }),
        ("non-finite", |d| d.time = f64::NAN),
    ];
    for (why, edit) in cases {
        let mut data = good.clone();
        edit(&mut data);
        let forged = snapshot::serialize(&data, &f.guid).unwrap();
        f.clear();
        let m = f.deserialize(&forged).expect_err(why).join(" ");
        assert!(m.contains("refused") && m.contains(why), "{why}: {m}");
    }
    // The untouched data round-trips.
    let again = snapshot::serialize(&good, &f.guid).unwrap();
    assert_eq!(again, bytes);
    assert!(f.deserialize(&again).is_ok());
}
