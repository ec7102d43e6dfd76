//! The default parameters, and the serde defaults of the fields a parameter file may leave out.
//! Separate from the types because the values come with their derivations (rods, the wheel disc,
//! the triangular plate) and reasons.

use super::{
    ContactLaw, ContactParams, DhRow, DriveParams, GaitParams, Handover, Inertia, InputParams, InputSource, KneeBranch,
    LegParams, LinkParams, MOUNT_AZIMUTH, MassProps, Method, Params, SolverParams, TangentAxes, WheelParams,
};
use nalgebra::Matrix3;
use std::f64::consts::FRAC_PI_2;

impl Default for Params {
    fn default() -> Self {
        let mount_radius = 0.15;
        let link_radius = 0.01;
        let lengths = [0.05, 0.12, 0.15];
        let masses = [0.15, 0.25, 0.30];
        let wheel_radius = WHEEL_RADIUS;
        let leg = |i: usize| -> LegParams {
            let az = MOUNT_AZIMUTH[i];
            let link = |j: usize| -> LinkParams {
                let (len, m) = (lengths[j], masses[j]);
                let alpha = if j == 0 { FRAC_PI_2 } else { 0.0 };
                let theta_offset = if j == 0 { az } else { 0.0 };
                // Links are rods from the proximal joint (x = -a in the distal frame) to the
                // distal frame. The lower link carries the braked wheel (0.1 kg disc at its
                // distal end, axis z3), so its COM sits nearer the foot.
                let (com, inertia) = if j < 2 {
                    ([-0.5 * len, 0.0, 0.0], Inertia::rod_x(m, len, link_radius))
                } else {
                    let (m_rod, m_wheel) = (m - WHEEL_MASS, WHEEL_MASS);
                    let c_rod = -0.5 * len;
                    let c = (m_rod * c_rod) / m; // wheel at x = 0
                    let mut i_rod = Inertia::rod_x(m_rod, len, link_radius);
                    i_rod[(1, 1)] += m_rod * (c_rod - c).powi(2);
                    i_rod[(2, 2)] += m_rod * (c_rod - c).powi(2);
                    let r2 = wheel_radius * wheel_radius;
                    let mut i_wheel = Matrix3::from_diagonal(&nalgebra::Vector3::new(
                        0.25 * m_wheel * r2,
                        0.25 * m_wheel * r2,
                        0.5 * m_wheel * r2,
                    ));
                    i_wheel[(1, 1)] += m_wheel * c * c;
                    i_wheel[(2, 2)] += m_wheel * c * c;
                    ([c, 0.0, 0.0], i_rod + i_wheel)
                };
                LinkParams {
                    dh: DhRow { theta_offset, d: 0.0, a: len, alpha },
                    body: MassProps { mass: m, com, inertia: Inertia::from_matrix(&inertia) },
                }
            };
            LegParams {
                mount: [mount_radius * crate::math::cos(az), mount_radius * crate::math::sin(az), 0.0],
                link: [link(0), link(1), link(2)],
            }
        };
        // Equilateral triangular plate with its vertices at the mounts: side s = r sqrt(3),
        // Izz = m s^2 / 12, Ixx = Iyy = m s^2 / 24 (+ thickness 20 mm).
        let (m_pl, s, t) = (3.0, mount_radius * 3f64.sqrt(), 0.02);
        let platform = MassProps {
            mass: m_pl,
            com: [0.0; 3],
            inertia: Inertia {
                xx: m_pl * s * s / 24.0 + m_pl * t * t / 12.0,
                yy: m_pl * s * s / 24.0 + m_pl * t * t / 12.0,
                zz: m_pl * s * s / 12.0,
                xy: 0.0,
                xz: 0.0,
                yz: 0.0,
            },
        };
        Params {
            gravity: 9.81,
            platform,
            leg: [leg(0), leg(1), leg(2)],
            wheel_radius,
            wheel: default_wheel(),
            contact: ContactParams {
                law: ContactLaw::Paper,
                k: 1e5,
                c1: 800.0,
                c2: 800.0,
                no_adhesion: true,
                ground_height: 0.0,
                mu: default_mu(),
                exponent: default_exponent(),
                hc_damping: default_hc_damping(),
                tangent_axes: TangentAxes::World,
                rolling_resistance: 0.0,
            },
            gait: GaitParams {
                cycle_period: 4.6,
                swing_duration: 0.19,
                swing_start: [0.85, 2.204, 4.403],
                step_length: 0.06,
                step_height: 0.03,
                body_height: 0.10,
                stance_radius: 0.22,
                leg_order: [2, 3, 1],
                body_shift: 0.9,
                cycles: 1,
                knee: KneeBranch::Up,
                liftoff_speed: default_liftoff_speed(),
                landing_speed: default_landing_speed(),
                load_time: default_load_time(),
                handover: Handover::On,
            },
            input: InputParams { source: InputSource::Gait, filter_frequency: 10.0 },
            solver: SolverParams {
                method: Method::Ros34pw2,
                rtol: 1e-6,
                atol: 1e-8,
                atol_velocity: 0.0,
                atol_force: default_atol_force(),
                energy_tol: default_energy_tol(),
                max_step: 5e-3,
                min_step: 1e-13,
                switch_step: default_switch_step(),
                dense_output: default_dense_output(),
                sliding: false,
                fixed_step: 1e-4,
                settle: true,
            },
            drive: [DriveParams::default(); super::DRIVES],
            terrain: super::TerrainParams::default(),
            mode: super::Mode::Walk,
            driving: super::DrivingParams::default(),
        }
    }
}

/// The disc lumped into each default link 3 above (a uniform 0.1 kg disc of the default
/// 0.03 m radius: m r^2 / 2 about the axle, m r^2 / 4 about a diameter), now the part that
/// spins. Its inertias are parameters of their own and do not follow a changed `wheel.radius`.
pub(super) fn default_wheel() -> WheelParams {
    let r2 = WHEEL_RADIUS * WHEEL_RADIUS;
    WheelParams { mass: WHEEL_MASS, axial: 0.5 * WHEEL_MASS * r2, diametral: 0.25 * WHEEL_MASS * r2 }
}

const WHEEL_MASS: f64 = 0.1;
const WHEEL_RADIUS: f64 = 0.03;

/// A rubber tyre on dry ground.
pub(super) fn default_mu() -> f64 {
    0.8
}

/// Hertz's exponent for a sphere (and near it for a short cylinder).
pub(super) fn default_exponent() -> f64 {
    1.5
}

/// The alpha that gives Hunt–Crossley the paper's normal damping c1 = 800 N s/m at the static
/// load: dFz/d(delta_dot) = 3/2 alpha k delta^n = 3/2 alpha F, so alpha = 2 c1 / (3 F) with F
/// the mean foot load m g / 3 of the default robot, for any k and n (docs/contact-laws.md).
pub(super) fn default_hc_damping() -> f64 {
    HC_DAMPING_DEFAULT
}

/// 2 c1 / (m g) for c1 = 800 N s/m and the default robot's weight, 5.10 kg (the test below).
pub(super) const HC_DAMPING_DEFAULT: f64 = 31.980_172_293_178_23;

pub(super) fn default_liftoff_speed() -> f64 {
    0.05
}
pub(super) fn default_landing_speed() -> f64 {
    0.02
}
pub(super) fn default_load_time() -> f64 {
    0.05
}

/// A direct drive: a drive whose gear ratio is not given turns with its joint.
pub(super) fn default_gear_ratio() -> f64 {
    1.0
}

/// An ideal gearbox: a drive whose efficiency is not given loses nothing.
pub(super) fn default_efficiency() -> f64 {
    1.0
}

/// One second: long against a step of the walk (0.2 s swings), short against a motor's
/// thermal time constant, so it flags a burst the peak limit lets through; before a window has
/// passed the RMS is over the time run (docs/drives.md).
pub(super) fn default_rms_window() -> f64 {
    1.0
}

pub(super) fn default_dense_output() -> bool {
    true
}

pub(super) fn default_switch_step() -> f64 {
    0.0
}

/// 5e-4 N: the platform's velocities to 6.3e-7 m/s on the default ground (c = 800 N s/m), the
/// torque error under the 1e-3 N m gate from k = 1e4 to 1e8 N/m at critical damping
/// (docs/integrators.md).
pub(super) fn default_atol_force() -> f64 {
    5e-4
}

/// 3e-5 W (plus `solver.rtol` times |P|): the default cycle's power balance within 7.8e-7 of
/// the integral of |P| at every output and for every contact law (issue 13 holds it to 1e-6),
/// for 18.4k right-hand sides with the paper's law (28.3k with every velocity to 1e-8 m/s). The
/// defects add up like a random walk, so the balance is not monotone in this tolerance: at
/// 1e-4 W the cycle takes 13.6k but passes 1e-6 in the left swing (1.7e-6 at 0.96 s), at 4e-5 W
/// 17.2k and 8.5e-7 (docs/integrators.md).
pub(super) fn default_energy_tol() -> f64 {
    3e-5
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The default alpha is what its doc comment derives, from the default robot's weight.
    #[test]
    fn hunt_crossley_default_damping_matches_the_paper_c1_at_the_static_load() {
        let p = Params::default();
        let alpha = 2.0 * p.contact.c1 / (p.total_mass() * p.gravity);
        assert!((HC_DAMPING_DEFAULT - alpha).abs() <= 1e-12 * alpha, "{HC_DAMPING_DEFAULT} against {alpha}");
    }
}
