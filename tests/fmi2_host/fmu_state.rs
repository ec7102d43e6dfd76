//! FMU states: get/set and serialize/deserialize round trips continue bit for bit (also with
//! ROS34PW2 across the left liftoff and while a wheel slides), damaged bytes are refused, and
//! states crafted with a recomputed checksum that no instance can be in are refused with a
//! reason (issue 17). The layout of the serialized bytes is written out here independently of
//! the FMU's reader; the hostile host reuses it.

use crate::host::*;
use fmi_sys::fmi2::*;
use std::ptr::null_mut;
use triwheel::Params;
use triwheel::fmu::variables::Table;

#[test]
fn fmu_state_round_trips_are_bit_identical() {
    let (b, dir) = load("state");
    let inst = Inst::new(&b, &dir, "state");
    inst.init();
    let dt = 1e-3;
    inst.run(0.0, dt, 300);
    let t1 = inst.get_real("time");
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { b.fmi2GetFMUstate(inst.c, &mut s) }, OK);
    let first = inst.run(t1, dt, 200);
    // In memory, same instance.
    assert_eq!(unsafe { b.fmi2SetFMUstate(inst.c, s) }, OK);
    assert_bitwise(&inst.run(t1, dt, 200), &first);
    // Serialized, into a fresh instance that never initialised, and after Terminate.
    let bytes = inst.serialize(s);
    let fresh = Inst::new(&b, &dir, "state-fresh");
    let mut s2 = fresh.restore(&bytes);
    assert_eq!(unsafe { b.fmi2FreeFMUstate(fresh.c, &mut s2) }, OK);
    assert!(s2.is_null());
    assert_bitwise(&fresh.run(t1, dt, 200), &first);
    assert_eq!(unsafe { b.fmi2Terminate(inst.c) }, OK);
    assert_eq!(unsafe { b.fmi2SetFMUstate(inst.c, s) }, OK);
    assert_bitwise(&inst.run(t1, dt, 50), &first[..50]);
    // GetFMUstate with a non-NULL state overwrites it.
    let keep = s;
    assert_eq!(unsafe { b.fmi2GetFMUstate(inst.c, &mut s) }, OK);
    assert_eq!(s, keep);

    // Damaged bytes: refused, and the instance carries on unchanged.
    let t2 = inst.get_real("time");
    let mut damaged = Vec::new();
    damaged.push(bytes[..bytes.len() / 2].to_vec());
    damaged.push(bytes[..bytes.len() - 1].to_vec());
    damaged.push(Vec::new());
    for pos in [0, 9, 20, bytes.len() / 2, bytes.len() - 1] {
        let mut d = bytes.clone();
        d[pos] ^= 0x10;
        damaged.push(d);
    }
    let mut longer = bytes.clone();
    longer.push(0);
    damaged.push(longer);
    for d in &damaged {
        let mut s3: fmi2FMUstate = null_mut();
        assert_eq!(
            unsafe { b.fmi2DeSerializeFMUstate(inst.c, d.as_ptr(), d.len(), &mut s3) },
            ERROR,
            "{} bytes",
            d.len()
        );
        assert!(s3.is_null());
    }
    assert!(inst.get_real("time") == t2);
    let again = inst.run(t2, dt, 10);
    assert_eq!(unsafe { b.fmi2SetFMUstate(inst.c, s) }, OK);
    assert_bitwise(&inst.run(t2, dt, 10), &again);
    // A pointer that is not one of ours is refused, not dereferenced.
    let mut bogus = 0x1234usize as fmi2FMUstate;
    assert_eq!(unsafe { b.fmi2SetFMUstate(inst.c, bogus) }, ERROR);
    assert_eq!(unsafe { b.fmi2FreeFMUstate(inst.c, &mut bogus) }, ERROR);
    assert_eq!(unsafe { b.fmi2FreeFMUstate(inst.c, &mut s) }, OK);
}

/// ROS34PW2's dense step (its Hermite slopes) and its located contact switches survive a
/// serialized round trip: from 0.83 s, across the left leg's liftoff, the restored instance
/// continues bit for bit, and the run equals the library's.
#[test]
fn fmu_state_round_trip_with_ros34pw2() {
    let mut p = Params::default();
    p.solver.method = triwheel::params::Method::Ros34pw2;
    round_trip_after("state34", &p, |inst| assert_eq!(inst.set_int("solver.method", 3), OK), 830, 40);
}

/// The same with sliding wheels, serialized inside the left liftoff's sliding phase: the
/// sliding branch is a function of the state, so the restored instance rebuilds it and goes on
/// bit for bit.
#[test]
fn fmu_state_round_trip_while_a_wheel_slides() {
    let mut p = Params::default();
    p.solver.sliding = true;
    round_trip_after("state-slide", &p, |inst| assert_eq!(inst.set_bool("solver.sliding", true), OK), 842, 20);
}

/// Runs an instance set up by `setup` for `before` 1 ms steps (equal to the library with
/// `params`), serializes its state, runs `after` steps more, and checks that a fresh instance
/// restored from the bytes runs those steps bit for bit.
/// The built-in drive plan into a turn (mode = 1): the FMU runs the library's drive and a
/// restored state goes on bit for bit (the dense step ahead and the travel log).
#[test]
fn fmu_state_round_trip_of_a_drive_into_a_turn() {
    let mut p = Params { mode: triwheel::params::Mode::Drive, ..Params::default() };
    p.driving.turn_radius = 1.0;
    p.driving.turn_start = 0.8;
    let setup = |i: &Inst| {
        assert_eq!(i.set_int("mode", 1), OK);
        assert_eq!(i.set_real("driving.turn_radius", 1.0), OK);
        assert_eq!(i.set_real("driving.turn_start", 0.8), OK);
    };
    round_trip_after("drive-plan", &p, setup, 900, 300);
}

/// input.mode through the FMU: a drive asked to walk at 1 s brakes, turns its legs and walks;
/// the FMU state taken while braking, while turning and while walking (a walk laid down where
/// the drive stopped) each continue bit for bit in a fresh instance, and `mode.stage` says
/// where the switch stands. Asking with host targets is refused naming input.mode.
#[test]
fn input_mode_switches_a_drive_to_a_walk_and_its_states_round_trip() {
    let (b, dir) = load("mode-switch");
    let inst = Inst::new(&b, &dir, "mode-switch");
    assert_eq!(inst.set_int("mode", 1), OK);
    inst.init();
    let dt = 1e-2;
    let stage = Table::new().outputs().position(|v| v.name == "mode.stage").unwrap();
    let first = inst.run(0.0, dt, 100);
    assert_eq!(first.last().unwrap()[stage], 1.0, "driving");
    assert_eq!(inst.set_int("input.mode", 1), OK, "{:?}", messages("mode-switch"));
    let mut t = 1.0;
    for (n, want) in [(50, 2.0), (200, 3.0), (300, 0.0)] {
        let rec = inst.run(t, dt, n);
        t += n as f64 * dt;
        assert_eq!(rec.last().unwrap()[stage], want, "stage at {t} s");
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(unsafe { b.fmi2GetFMUstate(inst.c, &mut s) }, OK);
        let bytes = inst.serialize(s);
        let ahead = inst.run(t, dt, 60);
        let fresh_name = format!("mode-switch-fresh-{n}");
        let fresh = Inst::new(&b, &dir, &fresh_name);
        let mut s2 = fresh.restore(&bytes);
        assert_bitwise(&fresh.run(t, dt, 60), &ahead);
        assert_eq!(unsafe { b.fmi2SetFMUstate(inst.c, s) }, OK);
        assert_eq!(unsafe { b.fmi2FreeFMUstate(fresh.c, &mut s2) }, OK);
        assert_eq!(unsafe { b.fmi2FreeFMUstate(inst.c, &mut s) }, OK);
    }
    // With the host's targets there is no built-in plan to switch.
    let (b2, dir2) = load("mode-switch-targets");
    let other = Inst::new(&b2, &dir2, "mode-switch-targets");
    assert_eq!(other.set_int("input.source", 2), OK);
    other.init();
    other.run(0.0, dt, 5);
    assert_ne!(other.set_int("input.mode", 2), OK);
    let said = messages("mode-switch-targets").join("\n");
    assert!(said.contains("input.mode") && said.contains("input.source = gait"), "{said}");
    assert_eq!(other.step(0.05, dt), OK, "the refused request leaves the run going");
}

fn round_trip_after(name: &str, params: &Params, setup: impl Fn(&Inst), before: usize, after: usize) {
    let (b, dir) = load(name);
    let inst = Inst::new(&b, &dir, name);
    setup(&inst);
    inst.init();
    let dt = 1e-3;
    assert_bitwise(&inst.run(0.0, dt, before), &direct_run(params, dt, before));
    let t1 = inst.get_real("time");
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { b.fmi2GetFMUstate(inst.c, &mut s) }, OK);
    let bytes = inst.serialize(s);
    let first = inst.run(t1, dt, after);
    let fresh_name = format!("{name}-fresh");
    let fresh = Inst::new(&b, &dir, &fresh_name);
    let mut s2 = fresh.restore(&bytes);
    assert_bitwise(&fresh.run(t1, dt, after), &first);
    assert_eq!(unsafe { b.fmi2FreeFMUstate(fresh.c, &mut s2) }, OK);
    assert_eq!(unsafe { b.fmi2FreeFMUstate(inst.c, &mut s) }, OK);
}

/// Where the pieces of a serialized FMU state are, from its documented layout (magic 8,
/// version 4, GUID length 4, GUID, payload length 8, payload, FNV-1a 64 of everything before),
/// found here independently of the FMU's reader.
pub(crate) struct Layout {
    pub(crate) payload: usize,
    n_fields: usize,
}

impl Layout {
    pub(crate) fn of(bytes: &[u8]) -> Layout {
        let glen = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
        Layout { payload: 16 + glen + 8, n_fields: Table::new().fields.len() }
    }
    fn mode(&self) -> usize {
        self.payload
    }
    fn terminated(&self) -> usize {
        self.payload + 1 + 8 + 1 + 8 + 8
    }
    /// The 9-byte (tag, value) entry of parameter `k` of the table's fields.
    fn param(&self, k: usize) -> usize {
        // After the inputs, input.mode (an i64).
        self.terminated() + 1 + 8 * triwheel::fmu::variables::N_INPUTS + 8 + 9 * k
    }
    /// The simulation's 16 doubles (time first), after the height map (terrain.file's u32
    /// length, here 0, and the u64 content hash) and the simulation's presence flag.
    fn sim_state(&self) -> usize {
        self.param(self.n_fields) + 4 + 8 + 1
    }
    /// With the built-in gait: after the next step's size, the switch part (mode, mode asked
    /// for, stage kind, a u32 count of no numbers), no filter, then the dense step's flag, y0
    /// and y1.
    fn dense_y1(&self) -> usize {
        self.sim_state() + 16 * 8 + 8 + 7 + 1 + 1 + 16 * 8
    }
}

/// FNV-1a 64 written out from its definition (offset basis 0xcbf29ce484222325, prime
/// 0x100000001b3), to recompute a crafted state's checksum as an attacker would.
fn fnv1a_64(data: &[u8]) -> u64 {
    data.iter().fold(0xcbf29ce484222325u64, |h, &b| (h ^ b as u64).wrapping_mul(0x100000001b3))
}

pub(crate) fn reseal(bytes: &mut [u8]) {
    let n = bytes.len() - 8;
    let sum = fnv1a_64(&bytes[..n]);
    bytes[n..].copy_from_slice(&sum.to_le_bytes());
}

fn put_f64(bytes: &mut [u8], at: usize, x: f64) {
    bytes[at..at + 8].copy_from_slice(&x.to_le_bytes());
}

fn get_f64(bytes: &[u8], at: usize) -> f64 {
    f64::from_le_bytes(bytes[at..at + 8].try_into().unwrap())
}

fn field_index(name: &str) -> usize {
    Table::new().fields.iter().position(|f| f.name == name).unwrap()
}

/// Defects 1 and 2: states with a recomputed checksum that no real instance can be in (mode
/// StepInProgress or Fatal, the integrator's time far behind, a Boolean 2, ...) are refused
/// with a reason, and the instance goes on exactly as before; the untouched state, resealed,
/// and a crafted but possible one are accepted (so the offsets here are right).
#[test]
fn crafted_states_with_a_recomputed_checksum_are_refused() {
    let (b, dir) = load("crafted");
    let inst = Inst::new(&b, &dir, "crafted");
    inst.init();
    inst.run(0.0, 1e-3, 1);
    let good = inst.state_bytes();
    let l = Layout::of(&good);
    assert_eq!(good[l.mode()], 2, "StepComplete");
    let t = inst.get_real("time");
    assert_eq!(get_f64(&good, l.sim_state()), t);
    let k_at = l.param(field_index("contact.k")) + 1;
    assert_eq!(get_f64(&good, k_at), 1e5);
    let y1 = get_f64(&good, l.dense_y1());
    assert!(y1 >= t && y1 < t + 5e-3, "dense step end {y1} at t = {t}");

    let craft = |f: &dyn Fn(&mut Vec<u8>)| {
        let mut c = good.clone();
        f(&mut c);
        reseal(&mut c);
        c
    };
    let refused: Vec<(&str, Vec<u8>, &str)> = vec![
        ("mode StepInProgress", craft(&|c| c[l.mode()] = 3), "StepInProgress"),
        ("mode StepCanceled", craft(&|c| c[l.mode()] = 5), "StepCanceled"),
        ("mode Fatal", craft(&|c| c[l.mode()] = 8), "Fatal"),
        ("mode 200", craft(&|c| c[l.mode()] = 200), "state-machine"),
        ("terminated = 2", craft(&|c| c[l.terminated()] = 2), "terminated flag"),
        ("terminated in StepComplete", craft(&|c| c[l.terminated()] = 1), "terminated flag"),
        ("time -65627 s", craft(&|c| put_f64(c, l.sim_state(), -65627.0)), "simulation time"),
        ("dense step ending at -65627 s", craft(&|c| put_f64(c, l.dense_y1(), -65627.0)), "last step's end"),
        ("dense step ending 1000 s ahead", craft(&|c| put_f64(c, l.dense_y1(), t + 1000.0)), "last step's end"),
        ("position 1e300 m", craft(&|c| put_f64(c, l.sim_state() + 8, 1e300)), "platform position"),
        ("speed 1e6 m/s", craft(&|c| put_f64(c, l.sim_state() + 8 * 11, 1e6)), "speed"),
        ("quaternion of norm 2", craft(&|c| put_f64(c, l.sim_state() + 8 * 4, 2.0)), "quaternion"),
        ("NaN work", craft(&|c| put_f64(c, l.sim_state() + 8 * 15, f64::NAN)), "not finite"),
        ("contact.k = 1e12", craft(&|c| put_f64(c, k_at, 1e12)), "contact.k"),
        (
            "Boolean parameter 2",
            craft(&|c| c[l.param(field_index("contact.no_adhesion")) + 1] = 2),
            "contact.no_adhesion",
        ),
    ];
    let reference = {
        let s = inst.state_bytes();
        let r = inst.run(t, 1e-3, 5);
        assert_eq!(inst.try_restore(&s), OK);
        r
    };
    for (what, bytes, needle) in &refused {
        let before = messages("crafted").len();
        assert_eq!(inst.try_restore(bytes), ERROR, "{what} accepted: {:?}", &messages("crafted")[before..]);
        let new = &messages("crafted")[before..];
        assert!(new.iter().any(|m| m.contains(needle)), "{what}: {new:?}");
        assert_eq!(inst.get_real("time"), t, "{what}");
    }
    // The instance is unchanged: it steps as it did, Reset and FreeInstance work.
    assert_bitwise(&inst.run(t, 1e-3, 5), &reference);
    // Accepted: the same bytes resealed, and a different but possible ground stiffness.
    let mut same = good.clone();
    reseal(&mut same);
    assert_eq!(same, good);
    assert_eq!(inst.try_restore(&same), OK);
    assert_eq!(inst.try_restore(&craft(&|c| put_f64(c, k_at, 2e5))), OK, "{:?}", messages("crafted"));
    assert_eq!(inst.get_real("contact.k"), 2e5);
    assert_eq!(inst.step(t, 1e-3), OK);
    assert_eq!(unsafe { b.fmi2Reset(inst.c) }, OK);
}

/// The drives' log is part of the FMU state (docs/drives.md): a state saved before the left
/// middle joint first goes over its 5 N.m peak limit (at 2.33 s) has its flag down, the run
/// from it raises it, and setting the state back lowers it again; in memory and serialized,
/// with an RMS window in the state too, the continuation is bit for bit.
#[test]
fn fmu_state_restores_the_drives_latch_and_rms_window() {
    let (b, dir) = load("drives-state");
    let inst = Inst::new(&b, &dir, "drives-state");
    assert_eq!(inst.set_real("drive.j2.peak_torque", 5.0), OK);
    assert_eq!(inst.set_real("drive.j3.rms_torque", 1.0), OK);
    assert_eq!(inst.set_real("drive.j3.rms_window", 0.4), OK);
    inst.init();
    let dt = 1e-2;
    inst.run(0.0, dt, 200);
    let t1 = inst.get_real("time");
    let flag = |i: &Inst| {
        let vr = vr_of("leg[2].joint[2].motor.over_limit", triwheel::fmu::variables::Base::Boolean);
        let mut v: fmi2Boolean = -1;
        assert_eq!(unsafe { b.fmi2GetBoolean(i.c, &vr, 1, &mut v) }, OK);
        v as f64
    };
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { b.fmi2GetFMUstate(inst.c, &mut s) }, OK);
    let first = inst.run(t1, dt, 60);
    let k = Table::new().outputs().position(|v| v.name == "leg[2].joint[2].motor.over_limit").unwrap();
    assert_eq!(first[0][k], 0.0);
    // The right middle joint went over at 0.98 s, before the state was saved: a restore that
    // lost the latch would show 0 here in the fresh instance below.
    let k3 = Table::new().outputs().position(|v| v.name == "leg[3].joint[2].motor.over_limit").unwrap();
    assert_eq!(first[0][k3], 1.0);
    assert_eq!(first.last().unwrap()[k], 1.0, "the left middle joint goes over 5 N.m at 2.33 s");
    assert_eq!(unsafe { b.fmi2SetFMUstate(inst.c, s) }, OK);
    assert_eq!(flag(&inst), 0.0, "setting the state back lowers the latch");
    assert_bitwise(&inst.run(t1, dt, 60), &first);
    let bytes = inst.serialize(s);
    let fresh = Inst::new(&b, &dir, "drives-state-fresh");
    let mut s2 = fresh.restore(&bytes);
    assert_eq!(unsafe { b.fmi2FreeFMUstate(fresh.c, &mut s2) }, OK);
    assert_bitwise(&fresh.run(t1, dt, 60), &first);
    assert_eq!(unsafe { b.fmi2FreeFMUstate(inst.c, &mut s) }, OK);
}

/// A drive from the host's drive targets (input.source = 3 with mode = 1): bad target values
/// are refused naming the input; the FMU state restores the run, the target filter and the
/// travel log (path length, the wheels' integrated spin angles) with it, bit for bit.
#[test]
fn fmu_state_round_trip_of_a_host_driven_drive() {
    let (b, dir) = load("drive-targets");
    let inst = Inst::new(&b, &dir, "drive-targets");
    assert_eq!(inst.set_int("mode", 1), OK);
    assert_eq!(inst.set_int("input.source", 3), OK);
    inst.init();
    assert_eq!(inst.set_real("input.leg[2].wheel.rate", 1e30), ERROR);
    assert!(logged("drive-targets", "input.leg[2].wheel.rate = 1e30: must be in"), "{:?}", messages("drive-targets"));
    for (name, v) in [
        ("input.leg[2].wheel.rate", -15.0),
        ("input.leg[3].wheel.rate", -17.0),
        ("input.leg[2].steer", -0.9),
        ("input.leg[3].steer", 1.2),
    ] {
        assert_eq!(inst.set_real(name, v), OK, "{name}");
    }
    let dt = 1e-2;
    inst.run(0.0, dt, 150);
    let t1 = inst.get_real("time");
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { b.fmi2GetFMUstate(inst.c, &mut s) }, OK);
    let bytes = inst.serialize(s);
    let first = inst.run(t1, dt, 80);
    let k = Table::new().outputs().position(|v| v.name == "travel.path_length").unwrap();
    assert!(first.last().unwrap()[k] > 0.5, "the robot drove {} m", first.last().unwrap()[k]);
    let fresh = Inst::new(&b, &dir, "drive-targets-fresh");
    let mut s2 = fresh.restore(&bytes);
    assert_bitwise(&fresh.run(t1, dt, 80), &first);
    assert_eq!(unsafe { b.fmi2FreeFMUstate(fresh.c, &mut s2) }, OK);
    assert_eq!(unsafe { b.fmi2FreeFMUstate(inst.c, &mut s) }, OK);
}
