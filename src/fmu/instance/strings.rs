//! The String parameter `terrain.file` (fmi2Get/SetString, fmi3Get/SetString): the height map
//! is read when the name is set, so a file that cannot be read or is malformed is refused at
//! that call, naming the file and the line. A relative name is resolved against the FMU's
//! resources directory (fmi2Instantiate's fmuResourceLocation, fmi3's resourcePath), an
//! absolute one taken as it is. The instance keeps the name as the host gave it; `Params`
//! the map's content hash ([`crate::height_map`] says why). A child module of the instance, so
//! it works on its private fields.

use super::Instance;
use crate::fmu::logger::Status;
use crate::fmu::standard::Access;
use crate::fmu::state_machine::{Call, Mode};
use crate::fmu::variables::Role;
use std::ffi::{CString, c_char};
use std::path::PathBuf;

/// `name` resolved: absolute as it is, relative against `resources`.
pub(super) fn resolve(resources: Option<&PathBuf>, name: &str) -> Result<PathBuf, String> {
    let p = PathBuf::from(name);
    if p.is_absolute() {
        return Ok(p);
    }
    match resources {
        Some(dir) => Ok(dir.join(p)),
        None => Err(format!(
            "terrain.file \"{name}\" is relative, but the instance has no resources directory to resolve it against (give an absolute path)"
        )),
    }
}

/// The content hash of the map named `name` (read and stored for the process), or why not.
pub(super) fn load_map(resources: Option<&PathBuf>, name: &str) -> Result<u64, String> {
    let path = resolve(resources, name)?;
    crate::height_map::load(&path, &path.display().to_string()).map(|m| m.hash()).map_err(|e| e.to_string())
}

impl Instance {
    /// fmi2GetString: the pointers stay valid until the next call of it (or the instance is
    /// freed).
    pub fn get_string(&mut self, vrs: &[u32], out: &mut [*const c_char]) -> Status {
        let fname = self.fname("fmi2GetString");
        if let Err(s) = self.check(Call::GetVariables, &fname) {
            return s;
        }
        let mut strings = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            match self.variable(Access::String, vr, &fname) {
                Ok(v) if v.role == Role::TerrainFile => {}
                Ok(v) => return self.refuse(format!("{fname}: {} is not a String parameter", v.name)),
                Err(s) => return s,
            }
            // The name came in through a C string, so it holds no NUL.
            strings.push(CString::new(self.terrain_file.clone()).unwrap_or_default());
        }
        for (o, s) in out.iter_mut().zip(&strings) {
            *o = s.as_ptr();
        }
        self.strings = strings;
        Status::Ok
    }

    /// fmi2SetString: `values` are the host's strings (None for NULL or not UTF-8). A fixed
    /// parameter, so before fmi2ExitInitializationMode only; the map is read here.
    pub fn set_string(&mut self, vrs: &[u32], values: &[Option<&str>]) -> Status {
        let fname = self.fname("fmi2SetString");
        if let Err(s) = self.check(Call::SetVariables, &fname) {
            return s;
        }
        if vrs.is_empty() {
            return Status::Ok;
        }
        let (mut file, mut map) = (self.terrain_file.clone(), self.params.terrain.map);
        for (&vr, value) in vrs.iter().zip(values) {
            let name = match self.variable(Access::String, vr, &fname) {
                Ok(v) => v.name.clone(),
                Err(s) => return s,
            };
            if !matches!(self.mode, Mode::Instantiated | Mode::InitializationMode) {
                return self.refuse(format!(
                    "{fname}: {name} is a fixed parameter: it can only be set before {} (state is {})",
                    self.fname("fmi2ExitInitializationMode"),
                    self.mode_name()
                ));
            }
            let Some(value) = value else {
                return self.refuse(format!("{fname}: {name}: the value is NULL or not UTF-8"));
            };
            map = if value.is_empty() {
                0
            } else {
                match load_map(self.resources.as_ref(), value) {
                    Ok(h) => h,
                    Err(e) => return self.refuse(format!("{fname}: {name} = \"{value}\": {e}")),
                }
            };
            file = value.to_string();
        }
        self.terrain_file = file;
        self.params.terrain.map = map;
        self.sim = None;
        self.outputs_valid = false;
        Status::Ok
    }
}
