//! The drives' rows of the output list (docs/drives.md): seven per drive, the nine leg
//! joints' and then the three wheels', after every older output (append-only). Apart from
//! `outputs.rs` because they are a group of their own that grows with the drives.

use super::{Feedthrough, OutputKind, Place, Row, Visit, real};

/// The drives' outputs (docs/drives.md): per drive the motor's torque and speed, the margin to
/// each limit (limit - value, negative over it; 0 where the limit is off) and the latched flag;
/// the nine leg joints' first, then the three wheels' (joint 4, `drive.j4`), which came after
/// them (append-only).
pub(super) fn drive_rows(v: &mut impl Visit) {
    for i in 0..3 {
        for j in 0..3 {
            drive_rows_of(v, Place { leg: Some(i), joint: Some(j) }, 4 * i + j, &JOINT_DRIVE_ROWS);
        }
    }
    for i in 0..3 {
        drive_rows_of(v, Place { leg: Some(i), joint: None }, 4 * i + 3, &WHEEL_DRIVE_ROWS);
    }
}

/// One drive's seven rows: name, unit, description (the six Reals, then the flag's).
type DriveRowTexts = [(&'static str, &'static str, &'static str); 7];

const JOINT_DRIVE_ROWS: DriveRowTexts = [
    (
        "leg[{i}].joint[{j}].motor.tau",
        "N.m",
        "Motor torque of the {joint} joint of the {leg} leg: tau/(N eta) driving, tau eta/N driven back, plus J_r N qdd",
    ),
    ("leg[{i}].joint[{j}].motor.speed", "rad/s", "Motor speed N qd of the {joint} joint of the {leg} leg"),
    (
        "leg[{i}].joint[{j}].motor.margin_peak",
        "N.m",
        "drive.j{j}.peak_torque - |motor torque| of the {joint} joint of the {leg} leg (0 when no limit)",
    ),
    (
        "leg[{i}].joint[{j}].motor.margin_rms",
        "N.m",
        "drive.j{j}.rms_torque - RMS motor torque over drive.j{j}.rms_window, {joint} joint of the {leg} leg (0 when no limit)",
    ),
    (
        "leg[{i}].joint[{j}].motor.margin_speed",
        "rad/s",
        "drive.j{j}.max_speed - |motor speed| of the {joint} joint of the {leg} leg (0 when no limit)",
    ),
    (
        "leg[{i}].joint[{j}].motor.margin_line",
        "N.m",
        "Torque the torque-speed line allows at the motor speed - |motor torque|, {joint} joint of the {leg} leg (0 when no line)",
    ),
    (
        "leg[{i}].joint[{j}].motor.over_limit",
        "",
        "A limit of the drive of the {joint} joint of the {leg} leg was exceeded at an accepted integrator step since the start (latched), or is now",
    ),
];

const WHEEL_DRIVE_ROWS: DriveRowTexts = [
    (
        "leg[{i}].wheel.motor.tau",
        "N.m",
        "Motor torque of the {leg} wheel's drive (joint 4): tau/(N eta) driving, tau eta/N driven back, plus J_r N qdd",
    ),
    ("leg[{i}].wheel.motor.speed", "rad/s", "Motor speed N qd of the {leg} wheel's drive"),
    (
        "leg[{i}].wheel.motor.margin_peak",
        "N.m",
        "drive.j4.peak_torque - |motor torque| of the {leg} wheel's drive (0 when no limit)",
    ),
    (
        "leg[{i}].wheel.motor.margin_rms",
        "N.m",
        "drive.j4.rms_torque - RMS motor torque over drive.j4.rms_window, {leg} wheel's drive (0 when no limit)",
    ),
    (
        "leg[{i}].wheel.motor.margin_speed",
        "rad/s",
        "drive.j4.max_speed - |motor speed| of the {leg} wheel's drive (0 when no limit)",
    ),
    (
        "leg[{i}].wheel.motor.margin_line",
        "N.m",
        "Torque the torque-speed line allows at the motor speed - |motor torque|, {leg} wheel's drive (0 when no line)",
    ),
    (
        "leg[{i}].wheel.motor.over_limit",
        "",
        "A limit of the {leg} wheel's drive was exceeded at an accepted integrator step since the start (latched), or is now",
    ),
];

/// The rows of drive `k` (of `drive_log::JOINTS`) at `at`, one call per row: with the rows in
/// a loop each value went through a match on its row number, and the values' writes could not
/// be placed when compiled ([`super::compute`] writes each at its place).
#[inline(always)]
fn drive_rows_of(v: &mut impl Visit, at: Place, k: usize, texts: &DriveRowTexts) {
    use Feedthrough::{AllInputs, StatesOnly};
    // The speeds are the prescribed motion's; the torques need the inputs' dynamics.
    let row = |n: usize, feedthrough| {
        let (name, unit, description) = texts[n];
        real(name, unit, description, feedthrough)
    };
    v.evaluation(at, row(0, AllInputs), move |s| s.drives[k].motor.tau);
    v.evaluation(at, row(1, StatesOnly), move |s| s.drives[k].motor.speed);
    v.evaluation(at, row(2, AllInputs), move |s| s.drives[k].margins.peak);
    v.evaluation(at, row(3, AllInputs), move |s| s.drives[k].margins.rms);
    v.evaluation(at, row(4, StatesOnly), move |s| s.drives[k].margins.speed);
    v.evaluation(at, row(5, AllInputs), move |s| s.drives[k].margins.line);
    let (name, unit, description) = texts[6];
    let over = Row { name, unit, description, kind: OutputKind::Boolean, feedthrough: AllInputs };
    v.evaluation(at, over, move |s| if s.drives[k].over_limit { 1.0 } else { 0.0 });
}
