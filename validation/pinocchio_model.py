"""Independent reference for TriWheel.fmu: the robot rebuilt in Pinocchio from the FMU's own
parameter start values (modelDescription.xml), with its own contact law and the floating-base
inverse dynamics of docs/dynamics.md §1.3:

    tau0  = rnea(q, v, [0_6, qdd_j], f_ext)
    M     = crba(q)
    a_b   = -M_bb^-1 tau0[:6]
    tau_j = tau0[6:] + M_jb a_b

Nothing here comes from the Rust sources; only the documented conventions are used:

* platform frame origin O_pl, free-flyer base; gravity -z (world), magnitude `gravity`;
* leg i mounted at `leg[i].mount.*` (translation only, platform axes) = DH frame 0 of the leg;
* standard DH per link j, A_j = Rz(theta_j) Tz(d_j) Tx(a_j) Rx(alpha_j), theta_j = q_j + offset_j,
  joint j turns about z_{j-1}; link j's frame is its distal frame (frame_j = frame_{j-1} A_j) and
  link j's COM and COM inertia are given in that distal frame;
* wheel centre = origin of link 3's distal frame, wheel axis = its z axis; contact at the lowest
  rim point; ground law in world axes on the material velocity of link 3 at that point.

Pinocchio joint frames: joint j of a leg is placed at frame_{j-1} * Rz(offset_j), so its joint
frame after the motion is J_j = frame_{j-1} Rz(theta_j) and frame_j = J_j D_j with
D_j = Tz(d_j) Tx(a_j) Rx(alpha_j). The link inertia is moved from frame_j into J_j by D_j.
Velocity index of leg i joint j: 6 + 3 (i - 1) + (j - 1).

Usage: `model = TriWheelPinocchio.from_fmu(path)`, then `model.evaluate(state)` with a `State`.
"""

import os
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Self

import numpy as np
import pinocchio as pin
from fmpy import read_model_description

LEGS = (1, 2, 3)
LINKS = (1, 2, 3)
# contact.law's values, in the FMU's order (its description lists them).
CONTACT_LAWS = ("paper", "paper_coulomb", "hunt_crossley")

# A parameter start value as read_parameters returns it, and a set of them by name.
Parameter = float | bool | int | str
Parameters = Mapping[str, Parameter]


# The drives (drive.*, docs/drives.md) came after the frozen profiles and act on none of their
# columns (tests/drives.rs: every other output keeps its bits); their defaults, all off.
DRIVE_DEFAULTS = {"gear_ratio": 1.0, "efficiency": 1.0, "rms_window": 1.0}


# The wheel joint's parameters (issue 32) came after the frozen profiles too: at these values
# (the disc that link 3 already carries, braked; the paper's world axes; no rolling resistance)
# a walk keeps every old output's bits (tests/wheel_joint.rs), so a profile without them is
# frozen with them here.
WHEEL_DEFAULTS = {
    "wheel.mass": 0.1,
    "wheel.inertia.axial": 4.5e-5,
    "wheel.inertia.diametral": 2.25e-5,
    "contact.tangent_axes": 0,
    "contact.rolling_resistance": 0.0,
}


# Gait options the frozen profiles predate, at the values that are the gait of before them
# (gait.handover = on: the swing foot is unloaded before it lifts).
GAIT_OPTION_DEFAULTS = {"gait.handover": 0}

# The terrain (issue 33, terrain.*) came after the frozen profiles as well: with terrain.kind =
# flat the ground runs its code of before and every output keeps its bits (tests/terrain.rs,
# docs/model.md "Terrain"), and the other fields are read only by the other kinds.
TERRAIN_DEFAULTS = {
    "terrain.kind": 0,
    "terrain.position": 0.0,
    "terrain.direction": 0.0,
    "terrain.width": 0.08,
    "terrain.depth": 0.06,
    "terrain.height": 0.05,
    "terrain.edge_radius": 0.005,
    "terrain.corner_radius": 0.04,
    "terrain.slope": 0.0,
    "terrain.file": "",
}


def frozen_parameter_diffs(current, frozen, what="FMU start value"):
    """The parameters whose `current` value is not the `frozen` profile's, as lines. A drive or
    wheel-joint, terrain or gait-option parameter the profile predates counts as frozen at its
    default (off, braked, flat, no height-map file, the handover on); so does `mode` = 0 (walk),
    and while walking every `driving.*` (the driving mode came after the profiles too, and a
    walk reads none of it: the walk's outputs keep their bits, tests/driving.rs and
    docs/testing.md)."""

    def unfrozen_drive_off(p):
        if p in frozen:
            return False
        if p in WHEEL_DEFAULTS:
            return current[p] == WHEEL_DEFAULTS[p]
        if p in TERRAIN_DEFAULTS:
            return current[p] == TERRAIN_DEFAULTS[p]
        if p in GAIT_OPTION_DEFAULTS:
            return current[p] == GAIT_OPTION_DEFAULTS[p]
        walking = current.get("mode", 0) == 0
        if p == "mode" or p.startswith("driving."):
            return walking
        return p.startswith("drive.") and current[p] == DRIVE_DEFAULTS.get(p.rsplit(".", 1)[1], 0.0)

    return [
        f"{p}: {what} {current.get(p)!r}, frozen profile {frozen.get(p)!r}"
        for p in sorted(set(current) | set(frozen))
        if current.get(p) != frozen.get(p) and not unfrozen_drive_off(p)
    ]


def read_parameters(fmu_path: str | os.PathLike) -> dict[str, Parameter]:
    """All parameter start values of the FMU, by name (Real -> float, Boolean -> bool,
    Integer/Enumeration -> int)."""
    md = read_model_description(fmu_path)
    params = {}
    for v in md.modelVariables:
        if v.causality != "parameter" or v.start is None:
            continue
        if v.type == "Real":
            params[v.name] = float(v.start)
        elif v.type == "Boolean":
            params[v.name] = v.start.strip().lower() in ("true", "1")
        elif v.type in ("Integer", "Enumeration"):
            params[v.name] = int(v.start)
        else:
            params[v.name] = v.start
    return params


def rot_x(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def euler_zyx_to_matrix(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Z-Y'-X'' intrinsic: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    return rot_z(yaw) @ rot_y(pitch) @ rot_x(roll)


def inertia_tensor(p: Parameters, prefix: str) -> np.ndarray:
    def g(k: str) -> float:
        return p[f"{prefix}.inertia.{k}"]

    return np.array(
        [
            [g("xx"), g("xy"), g("xz")],
            [g("xy"), g("yy"), g("yz")],
            [g("xz"), g("yz"), g("zz")],
        ]
    )


def vec3(p: Parameters, prefix: str) -> np.ndarray:
    return np.array([p[f"{prefix}.x"], p[f"{prefix}.y"], p[f"{prefix}.z"]])


def dh_fixed_part(d: float, a: float, alpha: float) -> pin.SE3:
    """D = Tz(d) Tx(a) Rx(alpha) as an SE3 (the q-independent part of A = Rz(theta) D)."""
    return pin.SE3(rot_x(alpha), np.array([a, 0.0, 0.0]) + np.array([0.0, 0.0, d]))


@dataclass
class State:
    """One state of the robot in the FMU's output conventions."""

    position: np.ndarray  # platform origin, world (body.x|y|z)
    euler: np.ndarray  # roll, pitch, yaw (Z-Y'-X'')
    velocity: np.ndarray  # world linear velocity of the platform origin (body.vx|vy|vz)
    omega: np.ndarray  # world angular velocity (body.wx|wy|wz)
    q: np.ndarray  # (3 legs, 3 joints)
    qd: np.ndarray
    qdd: np.ndarray


@dataclass
class Result:
    foot: np.ndarray  # (3, 3) contact points, world
    force: np.ndarray  # (3, 3) ground force on each wheel, world
    tau: np.ndarray  # (3, 3) joint load torques
    base_acceleration: np.ndarray  # a_b, Pinocchio free-flyer (local) coordinates


class TriWheelPinocchio:
    def __init__(self, params: Parameters) -> None:
        self.p = params
        p = params
        self.gravity = p["gravity"]
        self.radius = p["wheel.radius"]
        self.k = p["contact.k"]
        self.c1 = p["contact.c1"]
        self.c2 = p["contact.c2"]
        self.no_adhesion = bool(p["contact.no_adhesion"])
        self.ground = p["contact.ground_height"]
        self.law = CONTACT_LAWS[int(p.get("contact.law", 0))]
        self.mu = p.get("contact.mu", 0.8)
        self.exponent = p.get("contact.exponent", 1.5)
        self.hc_damping = p.get("contact.hc_damping", 0.0)

        model = pin.Model()
        model.gravity = pin.Motion(np.array([0.0, 0.0, -self.gravity]), np.zeros(3))
        base = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "platform")
        model.appendBodyToJoint(
            base,
            pin.Inertia(p["platform.mass"], vec3(p, "platform.com"), inertia_tensor(p, "platform")),
            pin.SE3.Identity(),
        )
        self.joint_ids: dict[tuple[int, int], int] = {}  # (leg, link) -> Pinocchio joint id
        self.wheel_offset: dict[int, pin.SE3] = {}  # D_3 of each leg: joint-3 frame -> distal frame of link 3
        for i in LEGS:
            parent = base
            # Placement of joint 1 in the platform frame: mount (translation only) then offset.
            placement = pin.SE3(np.eye(3), vec3(p, f"leg[{i}].mount"))
            for j in LINKS:
                pre = f"leg[{i}].link[{j}]"
                offset = p[f"{pre}.dh.theta_offset"]
                placement = placement * pin.SE3(rot_z(offset), np.zeros(3))
                jid = model.addJoint(parent, pin.JointModelRZ(), placement, f"leg{i}_joint{j}")
                dj = dh_fixed_part(p[f"{pre}.dh.d"], p[f"{pre}.dh.a"], p[f"{pre}.dh.alpha"])
                inertia_distal = pin.Inertia(p[f"{pre}.mass"], vec3(p, f"{pre}.com"), inertia_tensor(p, pre))
                model.appendBodyToJoint(jid, dj.act(inertia_distal), pin.SE3.Identity())
                self.joint_ids[(i, j)] = jid
                parent = jid
                placement = dj  # frame_j relative to J_j; next joint's offset is appended above
            self.wheel_offset[i] = placement
        self.model = model
        self.data = model.createData()
        assert model.nq == 7 + 9 and model.nv == 6 + 9

    @classmethod
    def from_fmu(cls, fmu_path: str | os.PathLike) -> Self:
        return cls(read_parameters(fmu_path))

    def total_mass(self) -> float:
        return sum(inertia.mass for inertia in self.model.inertias)

    def configuration(self, s: State) -> tuple[np.ndarray, np.ndarray]:
        """(q, v) of Pinocchio from a state in FMU conventions."""
        R = euler_zyx_to_matrix(*s.euler)
        quat = pin.Quaternion(R)
        q = np.concatenate([s.position, quat.coeffs(), np.asarray(s.q, float).reshape(9)])
        # Free-flyer velocity is the body twist in the platform (local) frame at its origin.
        v = np.concatenate([R.T @ s.velocity, R.T @ s.omega, np.asarray(s.qd, float).reshape(9)])
        return q, v

    def normal_force(self, height: float, zdot: float) -> float:
        """The law's normal force before the no-adhesion clamp at a rim height (< 0: pressing)
        and vertical speed: the paper's -c1 z' - k z, or Hunt-Crossley's
        k d^n (1 + 3/2 alpha d') with the penetration d = -z >= 0 and d' = -z'."""
        if self.law == "hunt_crossley":
            depth = max(-height, 0.0)
            return self.k * depth**self.exponent * (1.0 + 1.5 * self.hc_damping * -zdot)
        return -self.c1 * zdot - self.k * height

    def tangential_force(self, velocity: np.ndarray, fz: float) -> np.ndarray:
        """(Fx, Fy): the paper's viscous force -C v_t; for the bounded laws shrunk onto the
        friction cone of radius mu max(Fz, 0) when it lies outside."""
        ft = np.array([-self.c1 * velocity[0], -self.c2 * velocity[1]])
        if self.law != "paper":
            radius = self.mu * max(fz, 0.0)
            size = float(np.hypot(ft[0], ft[1]))
            if size > radius:
                ft = ft * (radius / size)
        return ft

    def ground_force(self, point: np.ndarray, velocity: np.ndarray) -> np.ndarray:
        """Ground force (world) on a wheel whose rim point `point` moves at `velocity`."""
        z = point[2]
        if z > self.ground:
            return np.zeros(3)
        fz = self.normal_force(z - self.ground, velocity[2])
        if self.no_adhesion:
            fz = max(fz, 0.0)
        return np.array([*self.tangential_force(velocity, fz), fz])

    def evaluate(self, s: State) -> Result:
        model, data = self.model, self.data
        q, v = self.configuration(s)
        pin.forwardKinematics(model, data, q, v)
        ez = np.array([0.0, 0.0, 1.0])
        fext = [pin.Force.Zero() for _ in range(model.njoints)]
        feet = np.zeros((3, 3))
        forces = np.zeros((3, 3))
        for n, i in enumerate(LEGS):
            jid = self.joint_ids[(i, 3)]
            oMi = data.oMi[jid]
            distal = oMi * self.wheel_offset[i]
            centre = distal.translation
            w = distal.rotation[:, 2]
            nvec = ez - np.dot(ez, w) * w
            point = centre - self.radius * nvec / np.linalg.norm(nvec)
            # Material velocity of link 3 at `point`: the joint's spatial velocity in world axes
            # (linear part = velocity of the body point at the world origin) shifted to `point`.
            vw = oMi.act(data.v[jid])
            vel = vw.linear + np.cross(vw.angular, point)
            f = self.ground_force(point, vel)
            # World force at `point` as a spatial force at the world origin, then in joint axes.
            fext[jid] = oMi.actInv(pin.Force(f, np.cross(point, f)))
            feet[n], forces[n] = point, f
        a = np.concatenate([np.zeros(6), np.asarray(s.qdd, float).reshape(9)])
        tau0 = pin.rnea(model, data, q, v, a, fext).copy()
        M = pin.crba(model, data, q).copy()
        M = np.triu(M) + np.triu(M, 1).T  # symmetric whatever the binding returns
        a_b = -np.linalg.solve(M[:6, :6], tau0[:6])
        tau = tau0[6:] + M[6:, :6] @ a_b
        return Result(feet, forces, tau.reshape(3, 3), a_b)
