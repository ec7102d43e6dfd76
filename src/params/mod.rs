//! Every parameter of the model, with its unit, default and the reason for the default.
//!
//! The paper's geometry and masses come from an unpublished CAD model, so the defaults are
//! representative values for a ~5 kg robot (see docs/parameters.md). Parameters are plain
//! data (serde) and immutable once a [`crate::model::Model`] is built from them; the mutable
//! simulation state lives elsewhere, as in Pinocchio's Model/Data split.
//!
//! Each scalar has a structured name (`contact.k`, `leg[2].link[3].mass`, ...). The same names
//! are used by `--set` on the command line, by parameter files and by the FMU's variables;
//! [`fields()`] is the one list of them.
//!
//! This file holds the types; one submodule each holds the defaults (`defaults.rs`), the table
//! of names, units, descriptions, ranges and access (`table.rs`, written in the row types of
//! `rows.rs`), its expansion into fields and the lookups by name (`fields.rs`), the type of
//! the fixed ranges (`ranges.rs`) and the rules of [`Params::validate`] (`validation.rs`). The
//! imports run one way: ranges, rows, table, fields, validation. What is public is re-exported
//! here, so every path stays `triwheel::params::...`.

use crate::error::{Error, Result};
use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};

mod defaults;
mod drive_rows;
pub use drive_rows::DriveParams;
mod fields;
mod ranges;
mod rows;
mod table;
mod validation;

pub use fields::{Field, FieldKind, Value, fields, range_of};
pub use ranges::{FIXED_STEP_MIN, Range};
pub use validation::COM_DISTANCE_MAX;

/// Drives per leg, one per joint index (joint 1 upper, 2 middle, 3 lower); the three legs share
/// them (`drive.j{j}.*`). A constant, not a literal 3, so that the wheel joints (a fourth per
/// leg) add one drive each by raising it and adding their rows.
pub const DRIVES: usize = 4;

/// Declares a parameter enum with its names written once: each variant's name is its serde
/// name (parameter files, `triwheel params`), its entry in the `*_CHOICES` list that the field
/// table parses and the FMU describes, and its place in `ALL`, which turns the FMU's integer back
/// into the variant. An index into the list is the variant's discriminant (`variant as usize`).
macro_rules! named_enum {
    (
        $(#[$attr:meta])*
        pub enum $name:ident, names in $choices:ident {
            $($(#[$vattr:meta])* $variant:ident = $text:literal,)+
        }
    ) => {
        $(#[$attr])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
        pub enum $name {
            $($(#[$vattr])* #[serde(rename = $text)] $variant,)+
        }

        impl $name {
            /// Every variant, in the order of its name list.
            pub const ALL: &'static [$name] = &[$($name::$variant),+];
        }

        /// The variants' names, in declaration order.
        pub const $choices: &[&str] = &[$($text),+];
    };
}

/// Standard Denavit–Hartenberg row: A = Rz(theta) Tz(d) Tx(a) Rx(alpha), theta = q + theta_offset.
/// Link j's frame sits at its distal end, as in the paper.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DhRow {
    /// rad; added to the joint angle q.
    pub theta_offset: f64,
    /// m
    pub d: f64,
    /// m
    pub a: f64,
    /// rad
    pub alpha: f64,
}

/// Symmetric inertia tensor about the centre of mass, kg m^2.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Inertia {
    pub xx: f64,
    pub yy: f64,
    pub zz: f64,
    pub xy: f64,
    pub xz: f64,
    pub yz: f64,
}

impl Inertia {
    pub fn matrix(&self) -> Matrix3<f64> {
        Matrix3::new(self.xx, self.xy, self.xz, self.xy, self.yy, self.yz, self.xz, self.yz, self.zz)
    }
    pub fn from_matrix(m: &Matrix3<f64>) -> Self {
        Self { xx: m[(0, 0)], yy: m[(1, 1)], zz: m[(2, 2)], xy: m[(0, 1)], xz: m[(0, 2)], yz: m[(1, 2)] }
    }
    /// The six components as the parameters' values, for messages: `(xx, yy, zz, xy, xz, yz)`.
    pub fn listed(&self) -> String {
        format!("({:?}, {:?}, {:?}, {:?}, {:?}, {:?})", self.xx, self.yy, self.zz, self.xy, self.xz, self.yz)
    }
    /// Solid cylinder along x (a link), about its centre.
    fn rod_x(m: f64, length: f64, radius: f64) -> Matrix3<f64> {
        let t = m * (3.0 * radius * radius + length * length) / 12.0;
        Matrix3::from_diagonal(&nalgebra::Vector3::new(0.5 * m * radius * radius, t, t))
    }
}

/// Mass properties of one rigid body. COM and inertia in the body's own frame (for a link:
/// its DH frame at the distal end, as eq. (2) uses p_Ci and J_Ci).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassProps {
    /// kg
    pub mass: f64,
    /// m, [x, y, z]
    pub com: [f64; 3],
    pub inertia: Inertia,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinkParams {
    pub dh: DhRow,
    #[serde(flatten)]
    pub body: MassProps,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LegParams {
    /// O_i0 in the platform frame, m.
    pub mount: [f64; 3],
    pub link: [LinkParams; 3],
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactParams {
    /// The law the ground follows at every foot (see [`ContactLaw`]). Parameter files from
    /// before the choice existed read as the paper's law.
    #[serde(default)]
    pub law: ContactLaw,
    /// Ground stiffness k: N/m for the paper's laws (Fz = -c1 zdot - k z); for Hunt–Crossley the
    /// coefficient of k delta^n, N/m^n.
    pub k: f64,
    /// Damping c1 on x and z, N s/m (for Hunt–Crossley on x only: its normal damping is
    /// `hc_damping`).
    pub c1: f64,
    /// Damping c2 on y, N s/m.
    pub c2: f64,
    /// Clamp Fz >= 0 (no adhesion). Off reproduces the paper's literal law, which lets the
    /// ground pull a foot that lifts off fast.
    pub no_adhesion: bool,
    /// Height of the ground plane, m.
    pub ground_height: f64,
    /// Friction coefficient mu of the bounded laws: |Ft| <= mu Fz.
    #[serde(default = "defaults::default_mu")]
    pub mu: f64,
    /// Hunt–Crossley's exponent n (1.5: Hertz's for a sphere; 1 gives a linear spring).
    #[serde(default = "defaults::default_exponent")]
    pub exponent: f64,
    /// Hunt–Crossley's damping alpha, s/m: Fz = k delta^n (1 + 3/2 alpha delta_dot).
    #[serde(default = "defaults::default_hc_damping")]
    pub hc_damping: f64,
    /// The axes of the tangential law: the paper's world x, y (walking; the default, so the walk
    /// stays the paper's for c1 != c2) or the wheel's longitudinal and lateral axes (driving:
    /// only those turn with a steered wheel). The two agree when c1 = c2.
    #[serde(default)]
    pub tangent_axes: TangentAxes,
    /// Rolling-resistance coefficient C_rr: a force C_rr N at the wheel centre against its
    /// rolling direction (N the normal force). 0 by default, so the energy checks stay exact.
    #[serde(default)]
    pub rolling_resistance: f64,
}

named_enum! {
    /// The axes the tangential damping (c1, c2) acts along.
    #[derive(Default)]
    pub enum TangentAxes, names in TANGENT_AXES_CHOICES {
        /// Default. The paper's: c1 on world x, c2 on world y.
        #[default]
        World = "world",
        /// c1 along the wheel's rolling direction on the ground (longitudinal, normal to the
        /// axle), c2 across it (lateral): the axes a turning vehicle's wheel law needs.
        Wheel = "wheel",
    }
}

/// The wheel's disc: the part of each link 3 that turns about the axle (joint 4, the z axis of
/// link 3's distal frame, at its origin). Link 3's own mass properties (`leg[i].link[3].*`) stay
/// those of the whole lower link with its wheel, as before the wheel joint, and the disc is split
/// off them: so a braked wheel is the old rigid link 3 exactly, and a parameter file written
/// before the joint still describes the same robot. The disc's centre of mass is on the axle at
/// the wheel centre and it is symmetric about the axle, so its inertia in link 3's frame does not
/// depend on the spin angle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelParams {
    /// kg
    pub mass: f64,
    /// About the axle, kg m^2.
    pub axial: f64,
    /// About a diameter through the centre, kg m^2.
    pub diametral: f64,
}

named_enum! {
    /// The ground's contact law. All three act at the lowest rim point, with the same outputs.
    #[derive(Default)]
    pub enum ContactLaw, names in LAW_CHOICES {
        /// Default. The paper's viscoelastic law: Ft = -C v_t, Fz = -c1 zdot - k z (clamped at
        /// 0 with `no_adhesion`). The tangential force does not depend on the normal load.
        #[default]
        Paper = "paper",
        /// The paper's normal law; the paper's viscous tangential force bounded by the friction
        /// cone |Ft| <= mu Fz (scaled back along itself), so it vanishes with the load.
        PaperCoulomb = "paper_coulomb",
        /// Fz = k delta^n (1 + 3/2 alpha delta_dot), delta = -z the penetration, clamped at 0;
        /// the tangential force as in `paper_coulomb`. Continuous at touchdown and liftoff.
        HuntCrossley = "hunt_crossley",
    }
}

named_enum! {
    /// The ground's shape (`terrain.kind`; see [`TerrainParams`]).
    #[derive(Default)]
    pub enum TerrainKind, names in TERRAIN_KIND_CHOICES {
        /// Default. The plane `contact.ground_height`, exactly as before the terrain existed.
        #[default]
        Flat = "flat",
        /// A ditch with vertical walls, rounded rims and floor corners.
        Ditch = "ditch",
        /// A step up with a vertical riser, a rounded top edge and foot.
        Step = "step",
        /// An inclined plane.
        Slope = "slope",
        /// A height map read from `terrain.file` (after the others: their integers keep their
        /// meaning).
        HeightMap = "height_map",
    }
}

// After `named_enum!`, which it uses.
mod terrain_rows;
pub use terrain_rows::TerrainParams;

named_enum! {
    /// Which knee solution the closed-form leg IK takes.
    pub enum KneeBranch, names in KNEE_CHOICES {
        /// Knee above the hip-to-foot line (spider posture), q3 < 0 with the default DH table.
        Up = "up",
        Down = "down",
    }
}

// After `named_enum!`, which it uses.
mod gait_choices;
pub use gait_choices::{HANDOVER_CHOICES, Handover};

named_enum! {
    /// Where the prescribed joint motion comes from.
    pub enum InputSource, names in SOURCE_CHOICES {
        /// The paper's walking algorithm, built in.
        Gait = "gait",
        /// Body pose and foot positions from outside, through a second-order filter and the IK.
        PoseTargets = "pose_targets",
        /// Joint angles from outside, through a second-order filter.
        JointAngles = "joint_angles",
        /// `mode = drive`: the left and right wheels' spin rates and joint-1 (steering) angles
        /// from outside, through the same filter; the legs hold the ride posture.
        DriveTargets = "drive_targets",
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GaitParams {
    /// s
    pub cycle_period: f64,
    /// Duration of one leg's swing (liftoff to landing), s.
    pub swing_duration: f64,
    /// Time in the cycle at which the k-th swing of `leg_order` starts, s.
    pub swing_start: [f64; 3],
    /// Forward (+x) advance of every foot per swing, m.
    pub step_length: f64,
    /// Apex height of the swinging foot, m.
    pub step_height: f64,
    /// Height of the platform origin above the ground, m.
    pub body_height: f64,
    /// Horizontal distance of each foot from the platform centre in the initial stance, m.
    pub stance_radius: f64,
    /// Order of the swings (legs 1 rear, 2 left, 3 right).
    pub leg_order: [usize; 3],
    /// Fraction of the way from the feet's centroid to the midpoint of the two stance feet to
    /// which the body shifts before a swing (1 = the platform centre over the stance line).
    pub body_shift: f64,
    /// Number of walking cycles; afterwards the robot stands still.
    pub cycles: u32,
    pub knee: KneeBranch,
    /// Upward speed of the swing foot, relative to the platform, at the end of its push-off
    /// ramp (the first 10 ms of the swing): the rim leaves the ground with about this speed
    /// and crosses z = 0 once, m/s.
    #[serde(default = "defaults::default_liftoff_speed")]
    pub liftoff_speed: f64,
    /// Downward speed of the swing foot's rim point over the ground at the planned touchdown,
    /// m/s (its horizontal speed there is zero); the leg then takes up the load by
    /// decelerating to rest over `gait.load_time`.
    #[serde(default = "defaults::default_landing_speed")]
    pub landing_speed: f64,
    /// Time over which a landed leg takes up its load, s.
    #[serde(default = "defaults::default_load_time")]
    pub load_time: f64,
    /// Whether the swing foot is unloaded before it lifts (see [`Handover`]).
    #[serde(default)]
    pub handover: Handover,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InputParams {
    pub source: InputSource,
    /// Natural frequency of the critically damped second-order filter on external targets, Hz.
    pub filter_frequency: f64,
}

named_enum! {
    pub enum Method, names in METHOD_CHOICES {
        /// Adaptive modified Rosenbrock triple (ode23s formula) with the contact Jacobian on the
        /// 6 platform DOF (the default until ROS34PW2 took over).
        Rosenbrock = "rosenbrock",
        /// Adaptive Dormand–Prince 5(4), the accuracy reference.
        Dopri5 = "dopri5",
        /// Classical Runge–Kutta 4 with fixed step `solver.fixed_step`.
        Rk4 = "rk4",
        /// Default. Adaptive ROS34PW2 (Rang & Angermann: order 3, L-stable, a W-method) with the
        /// same contact Jacobian and df/dt, located contact switches, and the triple's steps while
        /// a foot grazes a switching surface.
        Ros34pw2 = "ros34pw2",
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolverParams {
    pub method: Method,
    /// Relative tolerance of the adaptive methods.
    pub rtol: f64,
    /// Absolute tolerance of the positions and angles (m, rad), and of the velocities unless
    /// `atol_velocity` is set.
    pub atol: f64,
    /// Absolute tolerance of the platform's velocities (m/s, rad/s); 0: `atol`
    /// ([`SolverParams::velocity_atol`]).
    #[serde(default)]
    pub atol_velocity: f64,
    /// The velocities' absolute tolerance in force units, N: with `atol_velocity` at 0 the
    /// velocities are held to `atol_force / c`, c the ground's larger damping (`contact.c1`,
    /// `contact.c2`); 0: `atol` ([`SolverParams::velocity_atol`]).
    #[serde(default = "defaults::default_atol_force")]
    pub atol_force: f64,
    /// The Rosenbrock methods: the largest energy-balance defect of one step per unit of its length, W (the
    /// change of kinetic + potential energy minus the work of actuators and ground over the
    /// step); 0: not controlled ([`crate::integrator`], `ros34pw2.rs`).
    #[serde(default = "defaults::default_energy_tol")]
    pub energy_tol: f64,
    /// Largest step of the adaptive methods, s.
    pub max_step: f64,
    /// Smallest step before the adaptive methods give up, s.
    pub min_step: f64,
    /// Longest step of the triple that is accepted across a contact switch whatever its error
    /// estimate, s (0: never); ROS34PW2 locates switches instead, but hands grazing feet to the
    /// triple, whose steps this applies to. See `integrator::Rosenbrock`.
    #[serde(default = "defaults::default_switch_step")]
    pub switch_step: f64,
    /// Step past output times and interpolate there (Rosenbrock with the built-in gait only;
    /// external inputs may change at every communication point, so those land on it).
    #[serde(default = "defaults::default_dense_output")]
    pub dense_output: bool,
    /// ROS34PW2 only: a wheel resting on the ground (within 10 nm, too slow to leave that band)
    /// slides on it with Filippov's share of the tangential law instead of chattering across
    /// z = 0 (see `ground::Branch::Sliding`). Off by default: far cheaper on stiff ground,
    /// but it smooths out the chatter's micro-bounces, which the raw law's solution keeps.
    #[serde(default)]
    pub sliding: bool,
    /// Step of RK4, s.
    pub fixed_step: f64,
    /// Start from the static equilibrium on the ground (platform height, roll and pitch solved).
    pub settle: bool,
}

named_enum! {
    /// What the robot does: walk (the paper's gait, wheels braked) or drive (the side legs
    /// steer by joint 1, the wheels roll; `driving.*`).
    #[derive(Default)]
    pub enum Mode, names in MODE_CHOICES {
        #[default]
        Walk = "walk",
        Drive = "drive",
    }
}

named_enum! {
    /// Which way the built-in drive plan turns (seen from above, driving forward).
    pub enum TurnSide, names in TURN_SIDE_CHOICES {
        Left = "left",
        Right = "right",
    }
}

named_enum! {
    /// The rear (passive, unsteered) wheel while driving.
    pub enum RearWheel, names in REAR_WHEEL_CHOICES {
        /// Rolls freely: no longitudinal ground force (the massless-wheel limit).
        Free = "free",
        /// Braked: the full tangential law, as in the walk.
        Braked = "braked",
    }
}

mod driving_rows;
pub use driving_rows::DrivingParams;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Params {
    /// Magnitude of gravity along -z, m/s^2.
    pub gravity: f64,
    pub platform: MassProps,
    /// Legs 1 rear, 2 left, 3 right.
    pub leg: [LegParams; 3],
    /// Wheel radius, m (0 = point foot).
    pub wheel_radius: f64,
    /// The spinning disc of each wheel (the same for the three legs).
    #[serde(default = "defaults::default_wheel")]
    pub wheel: WheelParams,
    pub contact: ContactParams,
    pub gait: GaitParams,
    pub input: InputParams,
    pub solver: SolverParams,
    /// The joints' drives, by joint index (shared by the legs); all off by default, and
    /// parameter files from before drives existed read as all off.
    #[serde(default)]
    pub drive: [DriveParams; DRIVES],
    /// The ground's shape; flat by default, and parameter files from before the terrain
    /// existed read as flat.
    #[serde(default)]
    pub terrain: TerrainParams,
    /// Walk or drive; files from before the driving mode read as walking.
    #[serde(default)]
    pub mode: Mode,
    /// The built-in drive plan (read in `mode = drive`).
    #[serde(default)]
    pub driving: DrivingParams,
}

/// Mount azimuths of legs 1 rear, 2 left, 3 right (rad).
pub const MOUNT_AZIMUTH: [f64; 3] = [std::f64::consts::PI, std::f64::consts::PI / 3.0, -std::f64::consts::PI / 3.0];

impl Params {
    /// Whether two parameter sets give the same gait plan and inverse kinematics: they may
    /// differ only in the solver, the no-adhesion clamp and the drives, which the plan does not read. (The
    /// plan does read gravity and the masses, through the body shift; the ground height; and
    /// k, c1, c2, through the planned penetration and creep of the stance feet.)
    /// Conservative: a NaN anywhere makes it false.
    pub fn same_gait_plan(&self, other: &Params) -> bool {
        let plan_part = |p: &Params| {
            let mut q = *p;
            q.contact.no_adhesion = Params::default().contact.no_adhesion;
            q.solver = Params::default().solver;
            q.drive = Params::default().drive;
            q
        };
        plan_part(self) == plan_part(other)
    }
}

impl Params {
    /// The integrator's settings for the run: `solver.*`, with the energy control's tolerance
    /// `driving.energy_tol` in `mode = drive` (see [`DrivingParams`]).
    pub fn run_solver(&self) -> SolverParams {
        match self.mode {
            Mode::Walk => self.solver,
            Mode::Drive => SolverParams { energy_tol: self.driving.energy_tol, ..self.solver },
        }
    }

    /// Reads TOML (`.toml`) or JSON (anything else) and validates. A `terrain.file` in it (a
    /// height map) is resolved against the parameter file's directory (or taken as it is when
    /// absolute) and read ([`Params::use_height_map`]).
    pub fn load(path: &std::path::Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::ParamFile(format!("{}: {e}", path.display())))?;
        let p = terrain_rows::parse_param_file(&text, path)?;
        p.validate()?;
        Ok(p)
    }

    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("parameters always serialise")
    }

    pub fn total_mass(&self) -> f64 {
        self.platform.mass + self.leg.iter().flat_map(|l| l.link.iter()).map(|l| l.body.mass).sum::<f64>()
    }

    /// Link 3 of leg `i` (0-based) without its wheel disc: what stays rigid with the lower link
    /// when the wheel spins (`leg[i].link[3].*` is the lower link with its wheel). Mass, centre
    /// of mass and inertia about that centre, in link 3's distal frame, where the disc sits at
    /// the origin with its axle along z. Its mass may be zero (then its centre is the link's).
    pub fn link3_without_wheel(&self, i: usize) -> MassProps {
        let b = self.leg[i].link[2].body;
        let w = &self.wheel;
        let about_origin =
            |m: f64, c: nalgebra::Vector3<f64>| Matrix3::identity() * (m * c.norm_squared()) - c * c.transpose() * m;
        let c = nalgebra::Vector3::from(b.com);
        let m = b.mass - w.mass;
        let disc = Matrix3::from_diagonal(&nalgebra::Vector3::new(w.diametral, w.diametral, w.axial));
        let rest_at_origin = b.inertia.matrix() + about_origin(b.mass, c) - disc;
        let com = if m > 0.0 { c * (b.mass / m) } else { c };
        let inertia = rest_at_origin - about_origin(m.max(0.0), com);
        MassProps { mass: m, com: com.into(), inertia: Inertia::from_matrix(&inertia) }
    }

    /// The mean load of a foot when the robot stands on three, m g / 3, N: the load at which
    /// [`ContactParams::hunt_crossley_like`] matches the laws.
    pub fn mean_foot_load(&self) -> f64 {
        self.total_mass() * self.gravity / 3.0
    }
}

impl ContactParams {
    /// A foot's static sinkage under a vertical `load`, N (k d = load for the paper's laws,
    /// k d^n = load for Hunt–Crossley), m; infinite on a ground without stiffness. The same
    /// closed form as the Ground's, here because the parameters' own rules need it before
    /// any Ground is built.
    pub fn static_sinkage(&self, load: f64) -> f64 {
        if load <= 0.0 {
            return 0.0;
        }
        if self.k <= 0.0 {
            return f64::INFINITY;
        }
        match self.law {
            ContactLaw::Paper | ContactLaw::PaperCoulomb => load / self.k,
            ContactLaw::HuntCrossley => (load / self.k).powf(1.0 / self.exponent),
        }
    }

    /// The Hunt–Crossley ground that compares like with like with this paper's-law ground under
    /// a foot load `load` (N): the same static sinkage, k_hc = k^n load^(1-n) with this
    /// `exponent` n, and the same normal damping at the static point, alpha = 2 c1 / (3 load)
    /// (there dFz/d(delta_dot) = 3/2 alpha k delta^n = 3/2 alpha load). The tangential damping,
    /// mu and the rest are kept. Why these two: docs/contact-laws.md, "Comparing like with like".
    pub fn hunt_crossley_like(&self, load: f64) -> ContactParams {
        let n = self.exponent;
        ContactParams {
            law: ContactLaw::HuntCrossley,
            k: self.k.powf(n) * load.powf(1.0 - n),
            hc_damping: 2.0 * self.c1 / (3.0 * load),
            ..*self
        }
    }
}

impl SolverParams {
    /// The absolute tolerance of the platform's velocities on ground with damping `c1`, `c2`
    /// (N s/m): `atol_velocity` if set, else `atol_force / max(c1, c2)` if both are positive,
    /// else `atol`.
    ///
    /// Why a tolerance of its own, and why in force units: the walk's steps are set by the
    /// velocities (about 0.01 m/s, so atol + rtol |v| is 2e-8 where the positions get 1e-7
    /// from rtol |x|), and a velocity error costs torque only through the ground, as c times
    /// itself. A fixed velocity tolerance is either too tight on soft ground or too loose on
    /// stiff: 1e-8 m/s took 28.3k right-hand sides on the default ground for a torque error of
    /// 1.3e-5 N m, and still missed the 1e-3 N m gate at k = 1e8 N/m (4.0e-3); 1e-6 m/s took
    /// 9.0k but missed the gate from k = 1e6 N/m up. Held to 5e-4 N / c (6.3e-7 m/s on the
    /// default ground), with the energy control, every k from 1e4 to 1e8 N/m stays under the
    /// gate. Figures and commands: docs/integrators.md.
    pub fn velocity_atol(&self, c1: f64, c2: f64) -> f64 {
        let c = c1.max(c2);
        if self.atol_velocity > 0.0 {
            self.atol_velocity
        } else if self.atol_force > 0.0 && c > 0.0 && c1 >= 0.0 && c2 >= 0.0 {
            self.atol_force / c
        } else {
            self.atol
        }
    }

    /// Whether resting wheels slide (Filippov) rather than chatter: `sliding` with ROS34PW2.
    pub fn slides(&self) -> bool {
        self.sliding && self.method == Method::Ros34pw2
    }
}
