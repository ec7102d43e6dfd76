//! The little-endian byte codec of saved states: writers that append and a reader that
//! refuses, with a message, to read past the end or to take a damaged flag for a Boolean.
//! Shared by the simulation's own part of a saved state ([`crate::simulation`]) and the FMU-state
//! envelope around it (`fmi2/state_format.rs`), so that both speak one format.

use crate::state::{State, StateRate};

pub fn put_f64(p: &mut Vec<u8>, x: f64) {
    p.extend_from_slice(&x.to_bits().to_le_bytes());
}

/// time, position, quaternion (w x y z), twist (w, v), the two work integrals: 16 doubles.
pub fn put_state(p: &mut Vec<u8>, st: &State) {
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

/// The 12 tangent components and the two powers of a state rate: 14 doubles.
pub fn put_rate(p: &mut Vec<u8>, k: &StateRate) {
    for x in k.to_vec12().iter().chain([k.power_actuators, k.power_contact].iter()) {
        put_f64(p, *x);
    }
}

/// Reads what the writers above wrote, in order; every damage is a message.
pub struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    pub fn new(b: &'a [u8]) -> Self {
        Reader { b, at: 0 }
    }
    /// Bytes read so far.
    pub fn position(&self) -> usize {
        self.at
    }
    /// Bytes left to read.
    pub fn remaining(&self) -> usize {
        self.b.len() - self.at
    }
    pub fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.b.len()).ok_or("FMU state is truncated")?;
        let s = &self.b[self.at..end];
        self.at = end;
        Ok(s)
    }
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    /// A Boolean byte: 0 or 1, anything else is damage.
    pub fn flag(&mut self, what: &str) -> Result<bool, String> {
        match self.u8()? {
            b @ (0 | 1) => Ok(b == 1),
            b => Err(format!("refused: {what} is {b} in the FMU state, not 0 or 1")),
        }
    }
    pub fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().map_err(|_| "short")?))
    }
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().map_err(|_| "short")?))
    }
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
    /// A state as [`put_state`] wrote it.
    pub fn state(&mut self) -> Result<State, String> {
        let mut v = [0.0; 16];
        for x in &mut v {
            *x = self.f64()?;
        }
        Ok(State {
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
        })
    }
    /// A state rate as [`put_rate`] wrote it.
    pub fn rate(&mut self) -> Result<StateRate, String> {
        let mut v = nalgebra::SVector::<f64, 12>::zeros();
        for k in 0..12 {
            v[k] = self.f64()?;
        }
        let (pa, pc) = (self.f64()?, self.f64()?);
        Ok(StateRate::from_vec12(&v, pa, pc))
    }
}
