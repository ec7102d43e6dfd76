//! The simulation's own part of a saved state: the platform state, the integrator's next step,
//! the target filter, the dense-output step ahead, the gait's replanned plan and the drives' log. What makes a
//! run continue bit for bit lives here, next to [`Simulation`], so that the FMI layer only wraps
//! it (its envelope, parameters and state machine are `fmi2/state_format.rs`).

use super::{DenseAhead, Simulation};
use crate::byte_codec::{Reader, put_f64, put_rate, put_state};
use crate::drive_plan::DrivePlan;
use crate::gait::{Gait, Placement};
use crate::input_stage::InputStage;
use crate::integrator::DenseStep;
use crate::leg_turn::LegTurn;
use crate::params::Mode;

impl Simulation {
    /// Appends the run's state to `p`, in the order [`Simulation::read_saved`] reads it.
    pub fn write_saved(&self, p: &mut Vec<u8>) {
        put_state(p, &self.state);
        put_f64(p, self.integrator.next_step());
        self.write_switch(p);
        match self.input.filter() {
            None => p.push(0),
            Some(f) => {
                p.push(1);
                put_f64(p, f.omega);
                put_f64(p, f.t0);
                p.extend_from_slice(&(f.x.len() as u32).to_le_bytes());
                for v in f.x.iter().chain(&f.xd).chain(&f.u) {
                    put_f64(p, *v);
                }
            }
        }
        // Dense output: the integrator's last step (its cache is recomputed on demand).
        match &self.dense {
            None => p.push(0),
            Some(d) => {
                p.push(1);
                put_state(p, &d.step.y0);
                put_state(p, &d.step.y1);
                put_rate(p, &d.step.k1);
                put_rate(p, &d.step.k2);
                put_rate(p, &d.step.k3);
                p.push(d.step.hermite as u8);
                put_f64(p, d.step.h);
                p.push(d.step.seeds_secant as u8);
            }
        }
        // The gait's plan as its replans left it (it depends on the states measured at the
        // replan times, so it cannot be rebuilt from the parameters alone).
        match self.input.gait() {
            None => p.push(0),
            Some(g) => {
                p.push(1);
                let v = g.to_f64s();
                p.extend_from_slice(&(v.len() as u64).to_le_bytes());
                for x in v {
                    put_f64(p, x);
                }
            }
        }
        // The drives' RMS window and latches (their past cannot be rebuilt from the state).
        self.drives.write(p);
        // The path length and the free wheels' spin angles (integrals of the past).
        self.travel.write(p);
    }

    /// Puts a saved run into this simulation, freshly built from the saved parameters; a
    /// damaged or foreign part is a message and leaves nothing half-restored that is used.
    pub fn read_saved(&mut self, r: &mut Reader) -> Result<(), String> {
        self.state = r.state()?;
        let h_next = r.f64()?;
        self.read_switch(r)?;
        self.integrator.as_dyn().set_next_step(h_next);
        let has_filter = r.flag("the filter flag")?;
        match (has_filter, self.input.filter_mut()) {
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
            let (y0, y1) = (r.state()?, r.state()?);
            let (k1, k2, k3) = (r.rate()?, r.rate()?, r.rate()?);
            let hermite = r.flag("the Hermite flag")?;
            let h = r.f64()?;
            let seeds_secant = r.flag("the secant flag")?;
            self.dense =
                Some(DenseAhead { step: DenseStep { y0, y1, k1, k2, k3, h, hermite, seeds_secant }, cache: None });
        }
        let has_gait = r.flag("the gait flag")?;
        let params_now = *self.params();
        match (has_gait, self.input.gait_mut()) {
            (false, None) => {}
            (true, Some(g)) => {
                let n = r.u64()? as usize;
                if n > r.remaining() / 8 {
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
        self.drives.read(r)?;
        self.travel.read(r)
    }

    /// Where a switch of mode stands (`mode_switch`): the mode the robot is in, the one asked
    /// for, and the stage a switch may have put in place of the built one, with its numbers
    /// (the plans' parts that are not the parameters'). Before the filter and the gait parts,
    /// which are read into the stage this puts in place.
    fn write_switch(&self, p: &mut Vec<u8>) {
        p.push(self.scene.params.mode as u8);
        p.push(self.requested_mode as u8);
        let (kind, numbers) = match &self.input {
            InputStage::Gait(g) => match g.placement() {
                None => (0, Vec::new()),
                Some(pl) => (1, pl.to_f64s().to_vec()),
            },
            InputStage::Drive(d) => (2, d.to_f64s()),
            InputStage::Turn(t) => (3, t.to_f64s()),
            _ => (4, Vec::new()),
        };
        p.push(kind);
        p.extend_from_slice(&(numbers.len() as u32).to_le_bytes());
        for x in numbers {
            put_f64(p, x);
        }
    }

    fn read_switch(&mut self, r: &mut Reader) -> Result<(), String> {
        let mode = |v: u8| Mode::ALL.get(v as usize).copied().ok_or(format!("FMU state's mode {v} is not a mode"));
        let (now, asked) = (mode(r.u8()?)?, mode(r.u8()?)?);
        let kind = r.u8()?;
        let n = r.u32()? as usize;
        if n > 64 {
            return Err(format!("FMU state's switch part claims {n} numbers"));
        }
        let mut v = Vec::with_capacity(n);
        for _ in 0..n {
            v.push(r.f64()?);
        }
        if now != self.scene.params.mode {
            let scene = self.scene.in_mode(now).map_err(|e| format!("refused: the FMU state's mode: {e}"))?;
            self.integrator.set_solver(&scene.params.run_solver());
            self.scene = std::sync::Arc::new(scene);
        }
        self.requested_mode = asked;
        let bad = |what: &str| format!("refused: the FMU state's {what} is not one of these parameters");
        let scene = &self.scene;
        self.input = match (kind, &self.input) {
            (0 | 4, _) if n == 0 => return Ok(()),
            (1, _) => {
                let mut g = Gait::unplanned(scene).map_err(|e| e.to_string())?;
                g.set_placement(Some(Placement::from_f64s(&v).ok_or_else(|| bad("walk placement"))?));
                InputStage::Gait(g)
            }
            (2, _) => {
                let plan = DrivePlan::new(&scene.params, &scene.model).map_err(|e| e.to_string())?;
                InputStage::Drive(plan.restored(&v).ok_or_else(|| bad("drive plan"))?)
            }
            (3, _) => InputStage::Turn(LegTurn::from_f64s(&v).ok_or_else(|| bad("turn of the legs"))?),
            _ => return Err(format!("FMU state's stage kind {kind} is not one")),
        };
        Ok(())
    }
}
