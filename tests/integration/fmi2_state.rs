//! In-process tests of FMU states (get/set/free, serialisation in the versioned byte
//! format), fmi2Reset, and instances on several threads. The comparisons are on every
//! output, bit for bit, so that they stay meaningful with the full physics.

use crate::fmi2_common;

use std::ptr;

use fmi2_common::*;
use kayak_ergometer::fmi2::*;

const H: f64 = 1e-3;

fn run(fmu: &Fmu, t0: f64, n: usize) -> Vec<Vec<f64>> {
    (0..n)
        .map(|k| {
            assert_eq!(fmu.step(t0 + k as f64 * H, H), fmi2OK, "{}", fmu.log.text());
            fmu.all_outputs()
        })
        .collect()
}

fn bits(v: &[Vec<f64>]) -> Vec<Vec<u64>> {
    v.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

fn get_state(fmu: &Fmu) -> fmi2FMUstate {
    let mut s: fmi2FMUstate = ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut s) }, fmi2OK);
    assert!(!s.is_null());
    s
}

fn serialize(fmu: &Fmu, s: fmi2FMUstate) -> Vec<u8> {
    let mut n = 0usize;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(fmu.c, s, &mut n) },
        fmi2OK
    );
    let mut buf = vec![0u8; n];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(fmu.c, s, buf.as_mut_ptr() as *mut fmi2Byte, n) },
        fmi2OK
    );
    buf
}

#[test]
fn get_set_fmu_state_rewinds_and_replays_identically() {
    let fmu = Fmu::new();
    fmu.init();
    run(&fmu, 0.0, 20);
    let mut s = get_state(&fmu);
    let first = run(&fmu, 20.0 * H, 30);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, s) }, fmi2OK);
    assert!((fmu.last_successful_time() - 20.0 * H).abs() < 1e-15);
    let second = run(&fmu, 20.0 * H, 30);
    assert_eq!(bits(&first), bits(&second));
    // Overwriting an existing state, then freeing it.
    run(&fmu, 50.0 * H, 5);
    let mut again = s;
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut again) }, fmi2OK);
    assert_eq!(again, s, "the given state is reused");
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut s) }, fmi2OK);
    assert!(s.is_null());
}

#[test]
fn a_state_saved_before_initialisation_restores_the_state_machine() {
    let fmu = Fmu::new();
    let mut s = get_state(&fmu);
    fmu.init();
    run(&fmu, 0.0, 3);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, s) }, fmi2OK);
    assert_eq!(fmu.step(0.0, H), fmi2Error, "back in Instantiated");
    assert!(fmu.log.contains("not allowed in state Instantiated"));
    fmu.init();
    unsafe { fmi2FreeFMUstate(fmu.c, &mut s) };
}

#[test]
fn serialised_states_restore_in_another_instance_bit_identically() {
    let a = Fmu::new();
    assert_eq!(a.set_real(&[vr("task.strokeRate")], &[97.0]), fmi2OK);
    a.init();
    run(&a, 0.0, 25);
    let mut s = get_state(&a);
    let bytes = serialize(&a, s);
    assert_eq!(&bytes[..8], b"KAYAKFMU");
    assert_eq!(u32::from_le_bytes(bytes[8..12].try_into().unwrap()), 1);
    assert_eq!(
        u64::from_le_bytes(bytes[12..20].try_into().unwrap()) as usize,
        bytes.len() - 20
    );
    let cont_a = run(&a, 25.0 * H, 40);

    // A fresh instance, never initialised, takes the state over.
    let b = Fmu::new();
    let mut sb: fmi2FMUstate = ptr::null_mut();
    assert_eq!(
        unsafe {
            fmi2DeSerializeFMUstate(b.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut sb)
        },
        fmi2OK
    );
    assert_eq!(
        unsafe { fmi2SetFMUstate(b.c, sb) },
        fmi2OK,
        "{}",
        b.log.text()
    );
    assert_eq!(b.get_real(&[vr("task.strokeRate")]).unwrap(), vec![97.0]);
    let cont_b = run(&b, 25.0 * H, 40);
    assert_eq!(bits(&cont_a), bits(&cont_b));
    // Serialising the deserialised state gives the same bytes.
    assert_eq!(serialize(&b, sb), bytes);
    unsafe {
        fmi2FreeFMUstate(a.c, &mut s);
        fmi2FreeFMUstate(b.c, &mut sb);
    }
}

#[test]
fn corrupt_serialised_states_are_refused() {
    let fmu = Fmu::new();
    fmu.init();
    let mut s = get_state(&fmu);
    let good = serialize(&fmu, s);
    let mut cases = Vec::new();
    let mut bad_magic = good.clone();
    bad_magic[0] = b'X';
    cases.push((bad_magic, "magic"));
    let mut bad_version = good.clone();
    bad_version[8] = 9;
    cases.push((bad_version, "version"));
    cases.push((good[..good.len() - 1].to_vec(), "length"));
    cases.push((good[..10].to_vec(), "magic"));
    let text = String::from_utf8(good[20..].to_vec()).unwrap();
    let guid = kayak_ergometer::variables::guid();
    let other = text.replace(guid, "{00000000-0000-0000-0000-000000000000}");
    let mut foreign = good[..12].to_vec();
    foreign.extend_from_slice(&(other.len() as u64).to_le_bytes());
    foreign.extend_from_slice(other.as_bytes());
    cases.push((foreign, "another model"));
    let mut garbage = good[..12].to_vec();
    garbage.extend_from_slice(&3u64.to_le_bytes());
    garbage.extend_from_slice(b"{x]");
    cases.push((garbage, "corrupt"));
    for (bytes, what) in cases {
        let mut out: fmi2FMUstate = ptr::null_mut();
        let st = unsafe {
            fmi2DeSerializeFMUstate(
                fmu.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut out,
            )
        };
        assert_eq!(st, fmi2Error, "{what}");
        assert!(out.is_null());
        assert!(fmu.log.contains(what), "{what}: {}", fmu.log.text());
    }
    // Too small a buffer.
    let mut small = vec![0u8; good.len() - 1];
    assert_eq!(
        unsafe {
            fmi2SerializeFMUstate(fmu.c, s, small.as_mut_ptr() as *mut fmi2Byte, small.len())
        },
        fmi2Error
    );
    unsafe { fmi2FreeFMUstate(fmu.c, &mut s) };
    assert_eq!(fmu.step(0.0, H), fmi2OK);
}

#[test]
fn reset_and_rerun_is_identical() {
    let fmu = Fmu::new();
    fmu.init();
    let first = run(&fmu, 0.0, 30);
    assert_eq!(unsafe { fmi2Terminate(fmu.c) }, fmi2OK);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, fmi2OK);
    fmu.init();
    let second = run(&fmu, 0.0, 30);
    assert_eq!(bits(&first), bits(&second));
    // Reset from StepComplete, after changing a tunable parameter: back to the defaults.
    assert_eq!(fmu.set_real(&[vr("brake.p2")], &[-0.01]), fmi2OK);
    assert_eq!(unsafe { fmi2Reset(fmu.c) }, fmi2OK);
    fmu.init();
    assert_eq!(
        fmu.get_real(&[vr("brake.p2")]).unwrap(),
        vec![kayak_ergometer::Params::default().ergometer.brake_p2]
    );
    assert_eq!(bits(&run(&fmu, 0.0, 30)), bits(&first));
}

#[test]
fn two_instances_on_two_threads_equal_sequential_runs() {
    fn job(rate: f64) -> Vec<Vec<u64>> {
        let fmu = Fmu::new();
        assert_eq!(fmu.set_real(&[vr("task.strokeRate")], &[rate]), fmi2OK);
        fmu.init();
        bits(&run(&fmu, 0.0, 200))
    }
    let sequential = [job(80.0), job(100.0)];
    let threads = [80.0, 100.0].map(|r| std::thread::spawn(move || job(r)));
    let parallel: Vec<_> = threads.into_iter().map(|t| t.join().unwrap()).collect();
    assert_eq!(sequential[0], parallel[0]);
    assert_eq!(sequential[1], parallel[1]);
}
