//! The FMI entry points called with garbage and out of order: NULL and foreign instances, NULL
//! arrays, value references out of range or of another type, NaN parameters, steps of the
//! wrong size or before initialisation, random call sequences. Each call returns a documented
//! status (OK, Discard, Error; never Fatal, which is what a caught panic would give) and the
//! model keeps working after every refusal.

use proptest::prelude::*;
use std::ffi::{CString, c_void};
use std::ptr::{null, null_mut};
use tac_fmu::abi::*;
use tac_fmu::vars::{self, Kind};
use tac_fmu::{Fmi, Package, token};

const OK: i32 = 0;
const DISCARD: i32 = 2;
const ERROR: i32 = 3;

/// A resources folder with the paper's scenario (30 s), and its token.
fn resources(kind: Kind) -> (tempdir::Dir, CString, CString) {
    let sc = {
        let mut s = tac_sim::Scenario::paper();
        s.duration = 30.0;
        s
    };
    let exe = std::env::current_exe().unwrap();
    let files = tac_fmu::package::files(&Package {
        kind,
        fmi: Fmi::V3,
        scenario: &sc,
        library: &exe,
        date: "2026-12-25T00:00:00Z",
    })
    .unwrap();
    let dir = tempdir::Dir::new();
    let (_, toml) = files
        .iter()
        .find(|(n, _)| n == "resources/scenario.toml")
        .unwrap();
    std::fs::create_dir_all(dir.0.join("resources")).unwrap();
    std::fs::write(dir.0.join("resources/scenario.toml"), toml).unwrap();
    let t = token(kind, std::str::from_utf8(toml).unwrap());
    let path = CString::new(format!("{}/", dir.0.join("resources").display())).unwrap();
    (dir, CString::new(t).unwrap(), path)
}

/// A temporary folder removed at drop.
mod tempdir {
    pub struct Dir(pub std::path::PathBuf);
    impl Dir {
        pub fn new() -> Self {
            use std::sync::atomic::{AtomicU32, Ordering};
            static N: AtomicU32 = AtomicU32::new(0);
            let p = std::env::temp_dir().join(format!(
                "tac-fmu-abi-{}-{}",
                std::process::id(),
                N.fetch_add(1, Ordering::Relaxed)
            ));
            std::fs::create_dir_all(&p).unwrap();
            Dir(p)
        }
    }
    impl Drop for Dir {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

fn instantiate3(token: &CString, path: &CString) -> *mut c_void {
    // SAFETY: valid strings; no logger (messages go to stderr).
    unsafe {
        fmi3InstantiateCoSimulation(
            c"test".as_ptr(),
            token.as_ptr(),
            path.as_ptr(),
            0,
            0,
            0,
            0,
            null(),
            0,
            null_mut(),
            None,
            null_mut(),
        )
    }
}

#[test]
fn null_and_foreign_instances_are_refused_by_every_function() {
    let mut zeros = vec![0u64; 64];
    let foreign: *mut c_void = zeros.as_mut_ptr().cast();
    let (mut t, mut f64v, mut u, mut i, mut b) = (0u8, 0f64, 0u32, 0i32, 0u8);
    for inst in [null_mut(), foreign] {
        // SAFETY: every pointer NULL, or valid for what the call reads and writes; `foreign`
        // is readable memory whose tag is not an instance's.
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(inst, 0, 0.0, 0.0, 0, 0.0),
                ERROR
            );
            assert_eq!(fmi3ExitInitializationMode(inst), ERROR);
            assert_eq!(fmi3Terminate(inst), ERROR);
            assert_eq!(fmi3Reset(inst), ERROR);
            assert_eq!(fmi3SetDebugLogging(inst, 1, 0, null()), ERROR);
            assert_eq!(
                fmi3DoStep(inst, 0.0, 1e-3, 0, &mut t, &mut t, &mut t, &mut f64v),
                ERROR
            );
            let vr = [1u32];
            assert_eq!(fmi3GetFloat64(inst, vr.as_ptr(), 1, &mut f64v, 1), ERROR);
            assert_eq!(fmi3SetFloat64(inst, vr.as_ptr(), 1, &f64v, 1), ERROR);
            assert_eq!(fmi3GetUInt32(inst, vr.as_ptr(), 1, &mut u, 1), ERROR);
            assert_eq!(fmi3GetInt32(inst, vr.as_ptr(), 1, &mut i, 1), ERROR);
            assert_eq!(fmi3GetBoolean(inst, vr.as_ptr(), 1, &mut b, 1), ERROR);
            assert_eq!(fmi3EnterEventMode(inst), ERROR);
            assert_eq!(fmi3GetFMUState(inst, null_mut()), ERROR);
            fmi3FreeInstance(inst);
            assert_eq!(fmi2EnterInitializationMode(inst), ERROR);
            assert_eq!(fmi2SetupExperiment(inst, 0, 0.0, 0.0, 0, 0.0), ERROR);
            assert_eq!(fmi2DoStep(inst, 0.0, 1e-3, 0), ERROR);
            assert_eq!(fmi2GetReal(inst, vr.as_ptr(), 1, &mut f64v), ERROR);
            assert_eq!(fmi2SetInteger(inst, vr.as_ptr(), 1, &i), ERROR);
            assert_eq!(fmi2GetRealStatus(inst, 2, &mut f64v), ERROR);
            assert_eq!(fmi2CancelStep(inst), ERROR);
            fmi2FreeInstance(inst);
        }
    }
    assert!(
        zeros.iter().all(|&w| w == 0),
        "a foreign instance was written"
    );
}

#[test]
fn instantiation_refuses_what_is_not_this_fmu() {
    let (_dir, token, path) = resources(Kind::Controller);
    let other = CString::new("{tac-controller-0123456789abcdef}").unwrap();
    let plant = CString::new(token.to_str().unwrap().replace("controller", "plant")).unwrap();
    let nowhere = CString::new("/nonexistent/resources/").unwrap();
    for (t, p) in [(&other, &path), (&plant, &path), (&token, &nowhere)] {
        assert!(instantiate3(t, p).is_null());
    }
    // SAFETY: NULL strings are refused, not read.
    let i = unsafe {
        fmi3InstantiateCoSimulation(
            null(),
            null(),
            null(),
            0,
            0,
            0,
            0,
            null(),
            0,
            null_mut(),
            None,
            null_mut(),
        )
    };
    assert!(i.is_null());
    // Event mode is not offered; nor is model exchange.
    // SAFETY: valid strings.
    let i = unsafe {
        fmi3InstantiateCoSimulation(
            c"t".as_ptr(),
            token.as_ptr(),
            path.as_ptr(),
            0,
            0,
            1,
            0,
            null(),
            0,
            null_mut(),
            None,
            null_mut(),
        )
    };
    assert!(i.is_null());
    assert!(fmi3InstantiateModelExchange(null(), null(), null(), 0, 0, null_mut(), None).is_null());
    // FMI 2.0: model exchange refused, the same token and a URI to the same folder accepted.
    let uri = CString::new(format!(
        "file://{}",
        path.to_str().unwrap().replace(' ', "%20")
    ))
    .unwrap();
    // SAFETY: valid strings, NULL callbacks.
    unsafe {
        assert!(
            fmi2Instantiate(c"t".as_ptr(), 0, token.as_ptr(), uri.as_ptr(), null(), 0, 0).is_null()
        );
        let c = fmi2Instantiate(c"t".as_ptr(), 1, token.as_ptr(), uri.as_ptr(), null(), 0, 0);
        assert!(!c.is_null());
        fmi2FreeInstance(c);
    }
}

#[test]
fn refusals_leave_the_model_working() {
    let (_dir, token, path) = resources(Kind::Controller);
    let c = instantiate3(&token, &path);
    assert!(!c.is_null());
    let l = vars::layout(Kind::Controller);
    let kp = l.parameters as u32;
    let (mut t, mut last) = (0u8, 0.0);
    // SAFETY: these calls: `c` is a live instance; arrays valid for their lengths.
    unsafe {
        // A step before initialisation, NaN and out-of-range value references, NULL arrays.
        assert_eq!(
            fmi3DoStep(c, 0.0, 1e-3, 0, &mut t, &mut t, &mut t, &mut last),
            ERROR
        );
        assert_eq!(
            fmi3SetFloat64(c, [kp].as_ptr(), 1, [f64::NAN].as_ptr(), 1),
            ERROR
        );
        assert_eq!(
            fmi3SetFloat64(c, [9999].as_ptr(), 1, [1.0].as_ptr(), 1),
            ERROR
        );
        assert_eq!(fmi3SetFloat64(c, null(), 1, [1.0].as_ptr(), 1), ERROR);
        assert_eq!(fmi3SetFloat64(c, [kp].as_ptr(), 1, null(), 1), ERROR);
        assert_eq!(
            fmi3SetFloat64(c, [kp].as_ptr(), 1, [1.0].as_ptr(), 2),
            ERROR
        );
        // An output cannot be set; an Int32 is not a Float64.
        let u1 = l.commands as u32;
        assert_eq!(
            fmi3SetFloat64(c, [u1].as_ptr(), 1, [0.1].as_ptr(), 1),
            ERROR
        );
        let mode = l.extra as u32;
        assert_eq!(fmi3GetFloat64(c, [mode].as_ptr(), 1, &mut last, 1), ERROR);
        // A bad gain is refused when the model is built, named as the scenario key.
        assert_eq!(fmi3SetFloat64(c, [kp].as_ptr(), 1, [-5.0].as_ptr(), 1), OK);
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 1, 10.0), OK);
        assert_eq!(fmi3ExitInitializationMode(c), ERROR);
        // Back to the start, a good gain, and it runs.
        assert_eq!(fmi3Reset(c), OK);
        assert_eq!(fmi3SetFloat64(c, [kp].as_ptr(), 1, [12.0].as_ptr(), 1), OK);
        assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 1, 10.0), OK);
        assert_eq!(fmi3ExitInitializationMode(c), OK);
        assert_eq!(
            fmi3SetFloat64(c, [kp].as_ptr(), 1, [13.0].as_ptr(), 1),
            ERROR
        );
        assert_eq!(
            fmi3DoStep(c, 0.0, 2e-3, 0, &mut t, &mut t, &mut t, &mut last),
            ERROR
        );
        assert_eq!(
            fmi3DoStep(c, 0.5, 1e-3, 0, &mut t, &mut t, &mut t, &mut last),
            ERROR
        );
        // NaN inputs are the controller's to judge: a step, and a fault reported.
        let eta_x = l.signals as u32;
        assert_eq!(
            fmi3SetFloat64(c, [eta_x].as_ptr(), 1, [f64::NAN].as_ptr(), 1),
            OK
        );
        assert_eq!(
            fmi3DoStep(
                c,
                0.0,
                1e-3,
                0,
                null_mut(),
                null_mut(),
                null_mut(),
                &mut last
            ),
            OK
        );
        assert_eq!(last, 1e-3);
        let mut faults = 0i32;
        assert_eq!(fmi3GetInt32(c, [mode + 1].as_ptr(), 1, &mut faults, 1), OK);
        assert_ne!(faults & 1, 0, "MRU_NON_FINITE");
        // A command code outside 0..=3 is refused at the step.
        let command = (l.signals + 23) as u32;
        assert_eq!(fmi3SetInt32(c, [command].as_ptr(), 1, [7].as_ptr(), 1), OK);
        assert_eq!(
            fmi3DoStep(c, 1e-3, 1e-3, 0, &mut t, &mut t, &mut t, &mut last),
            ERROR
        );
        assert_eq!(fmi3SetInt32(c, [command].as_ptr(), 1, [2].as_ptr(), 1), OK);
        assert_eq!(
            fmi3DoStep(c, 1e-3, 1e-3, 0, &mut t, &mut t, &mut t, &mut last),
            OK
        );
        assert_eq!(fmi3Terminate(c), OK);
        fmi3FreeInstance(c);
    }
}

#[test]
fn the_plant_ends_with_its_scenario() {
    let (_dir, token, path) = resources(Kind::Plant);
    let p = instantiate3(&token, &path);
    let (mut event, mut t, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
    // SAFETY: a live instance; valid out-pointers.
    unsafe {
        assert_eq!(fmi3EnterInitializationMode(p, 0, 0.0, 0.0, 1, 0.05), OK);
        assert_eq!(fmi3ExitInitializationMode(p), OK);
        assert_eq!(
            fmi3DoStep(p, 0.0, 0.05, 0, &mut event, &mut t, &mut early, &mut last),
            OK
        );
        assert_eq!(t, 0);
        // A tick past the stop time is the scenario's last: the next step ends the run.
        assert_eq!(
            fmi3DoStep(p, 0.05, 0.01, 0, &mut event, &mut t, &mut early, &mut last),
            DISCARD
        );
        assert_eq!(t, 1);
        assert_eq!(
            fmi3DoStep(p, 0.06, 0.001, 0, &mut event, &mut t, &mut early, &mut last),
            ERROR
        );
        fmi3FreeInstance(p);
    }
}

/// One call of the random sequences.
#[derive(Debug, Clone)]
enum Call {
    Enter(f64, Option<f64>),
    Exit,
    Step(f64, f64),
    SetReal(u32, f64),
    SetInt(u32, i32),
    SetBool(u32, u8),
    GetReal(u32),
    GetInt(u32),
    Terminate,
    Reset,
}

fn call() -> impl Strategy<Value = Call> {
    let x = prop_oneof![any::<f64>(), -10.0..10.0f64, Just(f64::NAN), Just(1e-3)];
    prop_oneof![
        (x.clone(), proptest::option::of(x.clone())).prop_map(|(a, b)| Call::Enter(a, b)),
        Just(Call::Exit),
        (x.clone(), x.clone()).prop_map(|(a, b)| Call::Step(a, b)),
        (0u32..70, x).prop_map(|(v, a)| Call::SetReal(v, a)),
        (0u32..70, any::<i32>()).prop_map(|(v, a)| Call::SetInt(v, a)),
        (0u32..70, any::<u8>()).prop_map(|(v, a)| Call::SetBool(v, a)),
        (0u32..70).prop_map(Call::GetReal),
        (0u32..70).prop_map(Call::GetInt),
        Just(Call::Terminate),
        Just(Call::Reset),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Random call sequences on a controller and a plant, FMI 3.0 and 2.0: every status is
    /// OK, Discard or Error, never Fatal (a caught panic).
    #[test]
    fn random_call_sequences_never_panic(calls in proptest::collection::vec(call(), 1..40), plant in any::<bool>()) {
        let kind = if plant { Kind::Plant } else { Kind::Controller };
        let (_dir, token, path) = resources(kind);
        let c3 = instantiate3(&token, &path);
        let uri = CString::new(format!("file://{}", path.to_str().unwrap())).unwrap();
        // SAFETY: valid strings, NULL callbacks.
        let c2 = unsafe { fmi2Instantiate(c"t".as_ptr(), 1, token.as_ptr(), uri.as_ptr(), null(), 0, 0) };
        prop_assert!(!c3.is_null() && !c2.is_null());
        let (mut t, mut f, mut i) = (0u8, 0.0, 0i32);
        for call in &calls {
            // SAFETY: these calls: live instances; arrays valid for their lengths.
            let s = unsafe {
                match *call {
                    Call::Enter(a, b) => [
                        fmi3EnterInitializationMode(c3, 0, 0.0, a, u8::from(b.is_some()), b.unwrap_or(0.0)),
                        fmi2SetupExperiment(c2, 0, 0.0, a, i32::from(b.is_some()), b.unwrap_or(0.0))
                            .max(fmi2EnterInitializationMode(c2)),
                    ],
                    Call::Exit => [fmi3ExitInitializationMode(c3), fmi2ExitInitializationMode(c2)],
                    Call::Step(a, h) => [
                        fmi3DoStep(c3, a, h, 0, &mut t, &mut t, &mut t, &mut f),
                        fmi2DoStep(c2, a, h, 0),
                    ],
                    Call::SetReal(v, x) => [
                        fmi3SetFloat64(c3, &v, 1, &x, 1),
                        fmi2SetReal(c2, &v, 1, &x),
                    ],
                    Call::SetInt(v, x) => [
                        fmi3SetInt32(c3, &v, 1, &x, 1).min(fmi3SetUInt32(c3, &v, 1, &(x as u32), 1)),
                        fmi2SetInteger(c2, &v, 1, &x),
                    ],
                    Call::SetBool(v, x) => [
                        fmi3SetBoolean(c3, &v, 1, &x, 1),
                        fmi2SetBoolean(c2, &v, 1, &i32::from(x)),
                    ],
                    Call::GetReal(v) => [fmi3GetFloat64(c3, &v, 1, &mut f, 1), fmi2GetReal(c2, &v, 1, &mut f)],
                    Call::GetInt(v) => [fmi3GetInt32(c3, &v, 1, &mut i, 1), fmi2GetInteger(c2, &v, 1, &mut i)],
                    Call::Terminate => [fmi3Terminate(c3), fmi2Terminate(c2)],
                    Call::Reset => [fmi3Reset(c3), fmi2Reset(c2)],
                }
            };
            for s in s {
                prop_assert!(s == OK || s == DISCARD || s == ERROR, "{:?}: status {}", call, s);
            }
        }
        // SAFETY: live instances, freed once.
        unsafe {
            fmi3FreeInstance(c3);
            fmi2FreeInstance(c2);
        }
    }
}
