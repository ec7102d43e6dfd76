//! The bytes of a serialized FMU state (fmi2SerializeFMUstate, fmi2DeSerializeFMUstate):
//! magic, format version, GUID, payload length, payload, FNV-1a 64, with the payload's parts in
//! the order `serialize` writes them and `deserialize` reads them back.
//!
//! Separate from `instance.rs` because the layout, its writers and its readers change together
//! (and with them `STATE_VERSION`), and need nothing of the instance but its variable table and
//! a way to rebuild the simulation. What a decoded state must satisfy beyond its layout is
//! `state_checks.rs`. The simulation's own part (platform state, integrator, filter, dense
//! output, gait plan) is written and read by `Simulation` itself (`simulation/saved_state.rs`),
//! so this file knows no integrator internals.
//!
//! Version 9 added the height map after the parameter values: `terrain.file` (u32 length,
//! UTF-8) and its contents' hash (u64, 0 for none). Reading a state reads the named file again
//! and refuses the state, naming the file, when its contents are not the ones it was saved with
//! (a run restored onto another map would not be the run that was saved).

use crate::Simulation;
use crate::byte_codec::{Reader, put_f64};
use crate::error::Error as ModelError;
use crate::fmu::snapshot::Snapshot;
use crate::fmu::state_machine::Mode;
use crate::fmu::variables::{N_INPUTS, Table, fnv1a_64};
use crate::params::{FieldKind, Params, Value};

/// Serialized FMU state layout: magic, version, GUID, payload length, payload, FNV-1a 64.
const STATE_MAGIC: &[u8; 8] = b"TWFMUST\0";
const STATE_VERSION: u32 = 9;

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
    p.extend_from_slice(&s.mode_input.to_le_bytes());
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
    p.extend_from_slice(&(s.terrain_file.len() as u32).to_le_bytes());
    p.extend_from_slice(s.terrain_file.as_bytes());
    p.extend_from_slice(&s.params.terrain.map.to_le_bytes());
    match &s.sim {
        None => p.push(0),
        Some(sim) => {
            p.push(1);
            sim.write_saved(&mut p);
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
/// gait plan again), which the stored integrator, filter and gait state are then put into;
/// `load_map` reads the named height map (stored for the process) and gives its content hash.
pub(super) fn deserialize(
    table: &Table,
    bytes: &[u8],
    load_map: impl FnOnce(&str) -> Result<u64, String>,
    rebuild: impl FnOnce(&Params, f64) -> Result<Simulation, ModelError>,
) -> Result<Snapshot, String> {
    if bytes.len() < STATE_MAGIC.len() + 8 + 8 + 8 {
        return Err(format!("{} bytes are too few for an FMU state", bytes.len()));
    }
    let (body, sum) = bytes.split_at(bytes.len() - 8);
    let mut r = Reader::new(body);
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
    if plen != r.remaining() {
        return Err(format!("FMU state payload is {} bytes, header says {plen}", r.remaining()));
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
    let raw: [u8; 8] = r.take(8)?.try_into().map_err(|_| "short value")?;
    let mode_input = i64::from_le_bytes(raw);
    if !(0..crate::fmu::variables::MODE_INPUT_CHOICES.len() as i64).contains(&mode_input) {
        return Err(format!("refused: input.mode is {mode_input} in the FMU state"));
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
    let flen = r.u32()? as usize;
    let terrain_file =
        String::from_utf8(r.take(flen)?.to_vec()).map_err(|_| "terrain.file in the FMU state is not UTF-8")?;
    params.terrain.map = r.u64()?;
    check_map(&terrain_file, params.terrain.map, load_map)?;
    let sim = if r.flag("the simulation flag")? {
        // The plan was checked when the state's instance was initialised; a target out of
        // reach is found as a typed error when the run gets there.
        params.validate().map_err(|e| format!("refused: {e}"))?;
        let mut sim = rebuild(&params, start_time).map_err(|e| format!("rebuilding the simulation: {e}"))?;
        sim.read_saved(&mut r)?;
        Some(sim)
    } else {
        None
    };
    if r.remaining() != 0 {
        return Err(format!("{} unexpected bytes at the end of the FMU state", r.remaining()));
    }
    if !has_stop && stop.to_bits() != 0 {
        return Err("refused: a stop time is stored but not flagged".into());
    }
    let snap = Snapshot {
        mode,
        params,
        terrain_file,
        inputs,
        mode_input,
        start_time,
        stop_time: has_stop.then_some(stop),
        sim,
        last_successful_time,
        terminated,
    };
    super::state_checks::check_snapshot(&snap, table)?;
    Ok(snap)
}

/// The state's height map against the file it names: read again, its contents must be the
/// ones the state was saved with (their hash), else the state is refused naming the file.
fn check_map(file: &str, hash: u64, load_map: impl FnOnce(&str) -> Result<u64, String>) -> Result<(), String> {
    match (file.is_empty(), hash) {
        (true, 0) => Ok(()),
        (true, _) => {
            Err(format!("refused: the FMU state has a height map (content hash {hash:016x}) but no terrain.file"))
        }
        (false, 0) => Err(format!("refused: the FMU state names terrain.file \"{file}\" but has no map of it")),
        (false, _) => match load_map(file) {
            Ok(h) if h == hash => Ok(()),
            Ok(h) => Err(format!(
                "refused: the FMU state was saved with the height map terrain.file \"{file}\" of content hash {hash:016x}, but that file now holds another map (hash {h:016x})"
            )),
            Err(e) => Err(format!("refused: the FMU state's height map terrain.file \"{file}\": {e}")),
        },
    }
}
