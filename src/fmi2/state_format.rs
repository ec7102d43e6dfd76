//! The bytes of a serialized FMU state (fmi2SerializeFMUstate, fmi2DeSerializeFMUstate):
//! magic, format version, GUID, payload length, payload, FNV-1a 64, with the payload's parts in
//! the order `serialize` writes them and `deserialize` reads them back.
//!
//! Separate from `instance.rs` because the layout, its writers and its readers change together
//! (and with them `STATE_VERSION`), and need nothing of the instance but its variable table and
//! a way to rebuild the simulation. What a decoded state must satisfy beyond its layout is
//! `state_checks.rs`.

use super::instance::Snapshot;
use super::state_machine::Mode;
use super::variables::{N_INPUTS, Table, fnv1a_64};
use crate::Simulation;
use crate::error::Error as ModelError;
use crate::params::{FieldKind, Params, Value};

/// Serialized FMU state layout: magic, version, GUID, payload length, payload, FNV-1a 64.
const STATE_MAGIC: &[u8; 8] = b"TWFMUST\0";
const STATE_VERSION: u32 = 5;

/// `s` as bytes, for the build whose variable table is `table` (its GUID goes into the header,
/// its parameter fields give the order of the parameter values).
pub(super) fn serialize(table: &Table, s: &Snapshot) -> Vec<u8> {
    let mut p = Vec::with_capacity(1024);
    p.push(s.mode.to_u8());
    put_f64(&mut p, s.start_time);
    p.push(s.stop_time.is_some() as u8);
    put_f64(&mut p, s.stop_time.unwrap_or(0.0));
    put_f64(&mut p, s.last_successful_time);
    p.push(s.terminated as u8);
    for x in s.inputs {
        put_f64(&mut p, x);
    }
    for f in &table.fields {
        match f.get(&s.params) {
            Value::Real(x) => {
                p.push(0);
                put_f64(&mut p, x);
            }
            Value::Int(n) => {
                p.push(1);
                p.extend_from_slice(&n.to_le_bytes());
            }
            Value::Bool(b) => {
                p.push(2);
                p.extend_from_slice(&(b as u64).to_le_bytes());
            }
        }
    }
    match &s.sim {
        None => p.push(0),
        Some(sim) => {
            p.push(1);
            put_state(&mut p, &sim.state);
            put_f64(&mut p, sim.integrator.next_step());
            match sim.input.filter() {
                None => p.push(0),
                Some(f) => {
                    p.push(1);
                    put_f64(&mut p, f.omega);
                    put_f64(&mut p, f.t0);
                    p.extend_from_slice(&(f.x.len() as u32).to_le_bytes());
                    for v in f.x.iter().chain(&f.xd).chain(&f.u) {
                        put_f64(&mut p, *v);
                    }
                }
            }
            // Dense output: the integrator's last step (its cache is recomputed on demand).
            match &sim.dense {
                None => p.push(0),
                Some(d) => {
                    p.push(1);
                    put_state(&mut p, &d.step.y0);
                    put_state(&mut p, &d.step.y1);
                    put_rate(&mut p, &d.step.k1);
                    put_rate(&mut p, &d.step.k2);
                    put_rate(&mut p, &d.step.k3);
                    p.push(d.step.hermite as u8);
                    put_f64(&mut p, d.step.h);
                    p.push(d.step.seeds_secant as u8);
                }
            }
            // The gait's plan as its replans left it (it depends on the states measured at
            // the replan times, so it cannot be rebuilt from the parameters alone).
            match sim.input.gait() {
                None => p.push(0),
                Some(g) => {
                    p.push(1);
                    let v = g.to_f64s();
                    p.extend_from_slice(&(v.len() as u64).to_le_bytes());
                    for x in v {
                        put_f64(&mut p, x);
                    }
                }
            }
        }
    }
    let guid = table.guid.as_bytes();
    let mut out = Vec::with_capacity(p.len() + 64);
    out.extend_from_slice(STATE_MAGIC);
    out.extend_from_slice(&STATE_VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid);
    out.extend_from_slice(&(p.len() as u64).to_le_bytes());
    out.extend_from_slice(&p);
    let sum = fnv1a_64(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

/// Inverse of [`serialize`]; any damage gives a message, never a half-built state. `rebuild`
/// makes the simulation of the stored parameters at the stored start time (without checking the
/// gait plan again), which the stored integrator, filter and gait state are then put into.
pub(super) fn deserialize(
    table: &Table,
    bytes: &[u8],
    rebuild: impl FnOnce(&Params, f64) -> Result<Simulation, ModelError>,
) -> Result<Snapshot, String> {
    if bytes.len() < STATE_MAGIC.len() + 8 + 8 + 8 {
        return Err(format!("{} bytes are too few for an FMU state", bytes.len()));
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    let mut r = Reader { b: body, at: 0 };
    if r.take(8)? != STATE_MAGIC {
        return Err("not a TriWheel FMU state (format tag missing)".into());
    }
    let version = r.u32()?;
    if version != STATE_VERSION {
        return Err(format!("FMU state format version {version}, this binary reads {STATE_VERSION}"));
    }
    let glen = r.u32()? as usize;
    let guid = r.take(glen)?;
    if guid != table.guid.as_bytes() {
        return Err(format!(
            "FMU state is from another build (GUID {}, this binary {})",
            String::from_utf8_lossy(guid),
            table.guid
        ));
    }
    let plen = r.u64()? as usize;
    if plen != body.len() - r.at {
        return Err(format!("FMU state payload is {} bytes, header says {plen}", body.len() - r.at));
    }
    if fnv1a_64(body).to_le_bytes() != sum {
        return Err("FMU state checksum mismatch (bytes altered)".into());
    }
    let mode = Mode::from_u8(r.u8()?).ok_or("bad state-machine state")?;
    let start_time = r.f64()?;
    let has_stop = r.flag("the stop-time flag")?;
    let stop = r.f64()?;
    let last_successful_time = r.f64()?;
    let terminated = r.flag("the terminated flag")?;
    let mut inputs = [0.0; N_INPUTS];
    for x in &mut inputs {
        *x = r.f64()?;
    }
    let mut params = Params::default();
    for f in &table.fields {
        let tag = r.u8()?;
        let raw = r.take(8)?;
        let raw: [u8; 8] = raw.try_into().map_err(|_| "short value")?;
        let v = match (tag, f.kind) {
            (0, FieldKind::Real) => Value::Real(f64::from_le_bytes(raw)),
            (1, FieldKind::Int { .. } | FieldKind::Choice(_)) => Value::Int(i64::from_le_bytes(raw)),
            (2, FieldKind::Bool) => match u64::from_le_bytes(raw) {
                b @ (0 | 1) => Value::Bool(b == 1),
                b => return Err(format!("parameter {} is the Boolean {b} in the FMU state", f.name)),
            },
            _ => return Err(format!("parameter {} has the wrong kind in the FMU state", f.name)),
        };
        f.set(&mut params, v).map_err(|e| e.to_string())?;
    }
    let sim = if r.flag("the simulation flag")? {
        let state = read_state(&mut r)?;
        let h_next = r.f64()?;
        // The plan was checked when the state's instance was initialised; a target out of
        // reach is found as a typed error when the run gets there.
        params.validate().map_err(|e| format!("refused: {e}"))?;
        let mut sim = rebuild(&params, start_time).map_err(|e| format!("rebuilding the simulation: {e}"))?;
        sim.state = state;
        sim.integrator.as_dyn().set_next_step(h_next);
        let has_filter = r.flag("the filter flag")?;
        match (has_filter, sim.input.filter_mut()) {
            (false, None) => {}
            (true, Some(f)) => {
                let omega = r.f64()?;
                if omega.to_bits() != f.omega.to_bits() {
                    return Err(format!(
                        "refused: the target filter's frequency {omega} rad/s is not input.filter_frequency's {} rad/s",
                        f.omega
                    ));
                }
                f.t0 = r.f64()?;
                let n = r.u32()? as usize;
                if n != f.x.len() {
                    return Err(format!("FMU state has {n} filter channels, the model {}", f.x.len()));
                }
                for k in 0..n {
                    f.x[k] = r.f64()?;
                }
                for k in 0..n {
                    f.xd[k] = r.f64()?;
                }
                for k in 0..n {
                    f.u[k] = r.f64()?;
                }
            }
            _ => return Err("FMU state's input filter does not match input.source".into()),
        }
        if r.flag("the dense-output flag")? {
            let (y0, y1) = (read_state(&mut r)?, read_state(&mut r)?);
            let (k1, k2, k3) = (read_rate(&mut r)?, read_rate(&mut r)?, read_rate(&mut r)?);
            let hermite = r.flag("the Hermite flag")?;
            let h = r.f64()?;
            let seeds_secant = r.flag("the secant flag")?;
            sim.dense = Some(crate::simulation::DenseAhead {
                step: crate::integrator::DenseStep { y0, y1, k1, k2, k3, h, hermite, seeds_secant },
                cache: None,
            });
        }
        let has_gait = r.flag("the gait flag")?;
        let params_now = *sim.params();
        match (has_gait, sim.input.gait_mut()) {
            (false, None) => {}
            (true, Some(g)) => {
                let n = r.u64()? as usize;
                if n > (body.len() - r.at) / 8 {
                    return Err(format!("FMU state's gait plan claims {n} numbers, more than the state holds"));
                }
                let mut v = Vec::with_capacity(n);
                for _ in 0..n {
                    v.push(r.f64()?);
                }
                g.restore_f64s(&params_now, &v)
                    .ok_or("refused: the FMU state's gait plan is not a plan of this gait")?;
            }
            _ => return Err("FMU state's gait plan does not match input.source".into()),
        }
        Some(sim)
    } else {
        None
    };
    if r.at != body.len() {
        return Err(format!("{} unexpected bytes at the end of the FMU state", body.len() - r.at));
    }
    if !has_stop && stop.to_bits() != 0 {
        return Err("refused: a stop time is stored but not flagged".into());
    }
    let snap = Snapshot {
        mode,
        params,
        inputs,
        start_time,
        stop_time: has_stop.then_some(stop),
        sim,
        last_successful_time,
        terminated,
    };
    super::state_checks::check_snapshot(&snap, table)?;
    Ok(snap)
}

fn put_f64(p: &mut Vec<u8>, x: f64) {
    p.extend_from_slice(&x.to_bits().to_le_bytes());
}

/// time, position, quaternion (w x y z), twist (w, v), the two work integrals: 16 doubles.
fn put_state(p: &mut Vec<u8>, st: &crate::state::State) {
    let q = st.base.rot.quaternion();
    let (w, v) = (&st.base.twist.w, &st.base.twist.v);
    for x in [
        st.time,
        st.base.pos.x,
        st.base.pos.y,
        st.base.pos.z,
        q.w,
        q.i,
        q.j,
        q.k,
        w.x,
        w.y,
        w.z,
        v.x,
        v.y,
        v.z,
        st.work_actuators,
        st.work_contact,
    ] {
        put_f64(p, x);
    }
}

fn read_state(r: &mut Reader) -> Result<crate::state::State, String> {
    let mut v = [0.0; 16];
    for x in &mut v {
        *x = r.f64()?;
    }
    let st = crate::state::State {
        time: v[0],
        base: crate::dynamics::BaseState {
            pos: nalgebra::Vector3::new(v[1], v[2], v[3]),
            rot: nalgebra::UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(v[4], v[5], v[6], v[7])),
            twist: crate::spatial::Motion {
                w: nalgebra::Vector3::new(v[8], v[9], v[10]),
                v: nalgebra::Vector3::new(v[11], v[12], v[13]),
            },
        },
        work_actuators: v[14],
        work_contact: v[15],
    };
    Ok(st)
}

/// The 12 tangent components and the two powers of a state rate: 14 doubles.
fn put_rate(p: &mut Vec<u8>, k: &crate::state::StateRate) {
    for x in k.to_vec12().iter().chain([k.power_actuators, k.power_contact].iter()) {
        put_f64(p, *x);
    }
}

fn read_rate(r: &mut Reader) -> Result<crate::state::StateRate, String> {
    let mut v = nalgebra::SVector::<f64, 12>::zeros();
    for k in 0..12 {
        v[k] = r.f64()?;
    }
    let (pa, pc) = (r.f64()?, r.f64()?);
    Ok(crate::state::StateRate::from_vec12(&v, pa, pc))
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.b.len()).ok_or("FMU state is truncated")?;
        let s = &self.b[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    /// A Boolean byte: 0 or 1, anything else is damage.
    fn flag(&mut self, what: &str) -> Result<bool, String> {
        match self.u8()? {
            b @ (0 | 1) => Ok(b == 1),
            b => Err(format!("refused: {what} is {b} in the FMU state, not 0 or 1")),
        }
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().map_err(|_| "short")?))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().map_err(|_| "short")?))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
}
