//! A passage's dynamic state as plain data ([`PassageState`]) and back: FMU state
//! save/restore and serialization resume bit for bit.

use super::window::Window;
use super::{Passage, PassageState};
use crate::{Error, Result};

impl Passage {
    pub fn state(&self) -> PassageState {
        PassageState {
            speed: self.speed,
            next_speed: self.next_speed,
            settlement: self.settlement.clone(),
            next_settlement: self.next_settlement.clone(),
            step: self.step,
            window: [self.win.first, self.win.last],
            u: self.u.clone(),
            v: self.v.clone(),
            a: self.acc.clone(),
            vehicle_u: self.zu,
            vehicle_v: self.zv,
            vehicle_a: self.za,
            force: self.force,
            result: self.peaks.result.clone(),
            active: self.iface.active.clone(),
        }
    }

    pub fn set_state(&mut self, st: &PassageState) -> Result<()> {
        let nd = self.mesh.n_dof;
        let nm = self.mesh.n_meas;
        if st.u.len() != nd || st.v.len() != nd || st.a.len() != nd {
            return Err(Error::invalid(
                "passage state",
                format!("{} track DOFs", st.u.len()),
                format!("{nd} (a state of this track)"),
            ));
        }
        if st.settlement.len() != nm
            || st.next_settlement.len() != nm
            || st.result.sleepers.len() != nm
        {
            return Err(Error::invalid(
                "passage state",
                format!("{} sleepers", st.settlement.len()),
                format!("{nm} (a state of this track)"),
            ));
        }
        for (name, v) in [
            ("passage state speed", st.speed),
            ("passage state next speed", st.next_speed),
        ] {
            if !crate::vehicle::SPEED.range.accepts(v) {
                return Err(Error::invalid(
                    name,
                    v,
                    crate::vehicle::SPEED.range.describe(),
                ));
            }
        }
        if st.window[0] > st.window[1] || st.window[1] >= self.mesh.n_sl {
            return Err(Error::invalid(
                "passage state window",
                format!("{:?}", st.window),
                format!("sleepers within 0..{}", self.mesh.n_sl),
            ));
        }
        let speed_changed = st.speed != self.speed;
        self.speed = st.speed;
        if speed_changed || self.newmark.dt == 0.0 {
            self.set_time_step()?;
        }
        if st.step > self.n_steps {
            return Err(Error::invalid(
                "passage state step",
                st.step,
                format!("at most n_steps = {}", self.n_steps),
            ));
        }
        if st.active.len() != self.mesh.n_sl || (!self.iface.on && st.active.iter().any(|a| !a)) {
            return Err(Error::invalid(
                "passage state active",
                format!("{} sleepers", st.active.len()),
                format!("{} (a state of this track)", self.mesh.n_sl),
            ));
        }
        self.next_speed = st.next_speed;
        self.settlement.copy_from_slice(&st.settlement);
        if self.iface.on {
            self.self_weight_state()?;
            for (sl, &on) in st.active.iter().enumerate() {
                self.iface.set_bed(
                    &mut self.sys,
                    &mut self.keff.data,
                    &self.newmark,
                    &self.mesh,
                    sl,
                    on,
                );
            }
        }
        self.next_settlement.copy_from_slice(&st.next_settlement);
        self.step = st.step;
        self.u.copy_from_slice(&st.u);
        self.v.copy_from_slice(&st.v);
        self.acc.copy_from_slice(&st.a);
        self.zu = st.vehicle_u;
        self.zv = st.vehicle_v;
        self.za = st.vehicle_a;
        self.force = st.force;
        self.peaks.result = st.result.clone();
        self.win = Window::new(&self.mesh, st.window[0], st.window[1]);
        self.factor_window()
    }
}
