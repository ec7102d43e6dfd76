"""Independent trajectory reference for TriWheel.fmu (issue 4): the default walking cycle
simulated again, outside the FMU, with the Pinocchio model of validation/pinocchio_model.py
(built from the FMU's parameter start values, own ground law) integrated by scipy.

* Prescribed joint motion: the FMU's own outputs q, qd, qdd of the 9 joints on its output grid,
  interpolated between samples by a piecewise quintic Hermite (q, qd, qdd matched at both ends
  of every interval, so the interpolant is C2 and exact at the samples).
* Platform: Pinocchio free-flyer state (position, unit quaternion x y z w; body-frame linear and
  angular velocity). Its acceleration is the floating-base one of docs/dynamics.md §1.3:
  tau0 = rnea(q, v, [0_6, qdd_j], f_ext), a_b = -M_bb^-1 tau0[:6]; p' = R v_lin,
  quat' = 1/2 quat (x) (0, omega).
* Ground: the law of pinocchio_model.TriWheelPinocchio.ground_force (any of contact.law's),
  integrated as a hybrid system. Per wheel a mode, FREE (no force), CONTACT (the full law, e.g.
  the paper's Fz = -c1 z' - k (z - z_g)) or CLAMPED (no_adhesion: Fz = 0, the paper's tangential
  damping kept, the bounded laws' gone with Fz); the mode is constant inside an
  integration segment and every switch (rim point crossing the ground, unclamped Fz crossing
  zero) is located by a terminal solve_ivp event, then the integration restarts. So the
  integrator never steps across a discontinuity of the right-hand side.
* Output: the reference platform state at the FMU's output times, and the joint load torques,
  contact points and forces from TriWheelPinocchio.evaluate on that state (with the FMU's joint
  q, qd, qdd at the samples, which the interpolant reproduces exactly).
"""

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin
from numpy.typing import ArrayLike
from scipy.integrate import solve_ivp

from pinocchio_model import LEGS, LINKS, State, TriWheelPinocchio, euler_zyx_to_matrix

FREE, CONTACT, CLAMPED = 0, 1, 2
CHATTER_WINDOW = 1e-3  # s: more than CHATTER_SWITCHES located switches within it ...
CHATTER_SWITCHES = 8
CHATTER_SPAN = 2e-3  # s: ... and the next CHATTER_SPAN is integrated without events
MODE_NAMES = {FREE: "free", CONTACT: "contact", CLAMPED: "clamped"}

Run = Mapping[str, np.ndarray]  # an FMU run's outputs by name, "time" included
Switch = tuple[float, int, int, int]  # (time, leg, old mode, new mode)


class QuinticHermite:
    """Piecewise quintic Hermite through (t_k, y_k, y'_k, y''_k), vectorised over columns."""

    def __init__(self, t: ArrayLike, y: ArrayLike, yd: ArrayLike, ydd: ArrayLike) -> None:
        self.t = np.asarray(t, float)
        h = np.diff(self.t)[:, None]
        y, yd, ydd = (np.asarray(a, float) for a in (y, yd, ydd))
        a0, a1, a2 = y[:-1], h * yd[:-1], 0.5 * h**2 * ydd[:-1]
        Y = y[1:] - (a0 + a1 + a2)
        V = h * yd[1:] - (a1 + 2.0 * a2)
        A = h**2 * ydd[1:] - 2.0 * a2
        a3 = 10.0 * Y - 4.0 * V + 0.5 * A
        a4 = -15.0 * Y + 7.0 * V - A
        a5 = 6.0 * Y - 3.0 * V + 0.5 * A
        self.c = np.stack([a0, a1, a2, a3, a4, a5])  # (6, n - 1, m), in s = (t - t_k) / h
        self.h = h[:, 0]

    def __call__(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(y, y', y'') at a scalar time t inside [t_0, t_n]."""
        k = min(max(int(np.searchsorted(self.t, t, side="right")) - 1, 0), len(self.h) - 1)
        h = self.h[k]
        s = (t - self.t[k]) / h
        a0, a1, a2, a3, a4, a5 = self.c[:, k]
        y = a0 + s * (a1 + s * (a2 + s * (a3 + s * (a4 + s * a5))))
        d1 = a1 + s * (2 * a2 + s * (3 * a3 + s * (4 * a4 + s * 5 * a5)))
        d2 = 2 * a2 + s * (6 * a3 + s * (12 * a4 + s * 20 * a5))
        return y, d1 / h, d2 / h**2


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """3-vector cross product (np.cross costs ~10 us a call, which dominates the RHS)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def joint_columns(run: Run, what: str) -> np.ndarray:
    """(samples, 9) array of the joints' `what` (q, qd or qdd), legs then links."""
    return np.column_stack([run[f"leg[{i}].joint[{j}].{what}"] for i in LEGS for j in LINKS])


def joint_motion(run: Run) -> QuinticHermite:
    return QuinticHermite(run["time"], joint_columns(run, "q"), joint_columns(run, "qd"), joint_columns(run, "qdd"))


def initial_base_state(run: Run, k: int = 0) -> np.ndarray:
    """Free-flyer (q[:7], v[:6]) from the FMU's platform outputs at sample k."""

    def g(n: str) -> float:
        return float(run[n][k])

    R = euler_zyx_to_matrix(g("body.roll"), g("body.pitch"), g("body.yaw"))
    pos = np.array([g("body.x"), g("body.y"), g("body.z")])
    vel = np.array([g("body.vx"), g("body.vy"), g("body.vz")])
    omega = np.array([g("body.wx"), g("body.wy"), g("body.wz")])
    quat = pin.Quaternion(R).coeffs()
    return np.concatenate([pos, quat, R.T @ vel, R.T @ omega])


def quat_to_matrix(quat: np.ndarray) -> np.ndarray:
    """Rotation matrix of a quaternion given as (x, y, z, w), normalised first."""
    return pin.Quaternion(quat[3], quat[0], quat[1], quat[2]).normalized().matrix()


def matrix_to_euler(R: np.ndarray) -> np.ndarray:
    """Inverse of R = Rz(yaw) Ry(pitch) Rx(roll) (pitch inside +-90 deg)."""
    roll = np.arctan2(R[2, 1], R[2, 2])
    pitch = -np.arcsin(np.clip(R[2, 0], -1.0, 1.0))
    yaw = np.arctan2(R[1, 0], R[0, 0])
    return np.array([roll, pitch, yaw])


@dataclass
class Trajectory:
    t: np.ndarray  # output times
    y: np.ndarray  # (n, 13) free-flyer state: p, quat (x y z w), v_lin (body), omega (body)
    switches: list[Switch] = field(default_factory=list)  # (time, leg, old mode, new mode)
    nfev: int = 0
    segments: int = 0
    chatter: list[tuple[float, float]] = field(default_factory=list)  # spans integrated without event location


class TrajectoryReference:
    def __init__(self, model: TriWheelPinocchio, motion: QuinticHermite) -> None:
        self.m = model
        self.motion = motion
        self.nfev = 0
        self._surf_cache = (None, None)
        self.first_step: float | None = None

    # --- kinematics and forces -------------------------------------------------------------
    def _config(self, t: float, y: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        qj, qdj, qddj = self.motion(t)
        quat = y[3:7] / np.sqrt(y[3:7] @ y[3:7])
        q = np.concatenate([y[:3], quat, qj])
        v = np.concatenate([y[7:13], qdj])
        return q, v, qddj

    def contacts(self, q: np.ndarray, v: np.ndarray) -> list[tuple[int, pin.SE3, np.ndarray, np.ndarray]]:
        """Per leg: lowest rim point and the material velocity there (world), as in
        TriWheelPinocchio.evaluate, with the joint id of link 3 and its placement. Needs nothing
        but forwardKinematics(q, v)."""
        m = self.m
        pin.forwardKinematics(m.model, m.data, q, v)
        ez = np.array([0.0, 0.0, 1.0])
        out = []
        for i in LEGS:
            jid = m.joint_ids[(i, 3)]
            oMi = m.data.oMi[jid]
            distal = oMi * m.wheel_offset[i]
            w = distal.rotation[:, 2]
            nvec = ez - np.dot(ez, w) * w
            point = distal.translation - m.radius * nvec / np.sqrt(nvec @ nvec)
            vw = oMi.act(m.data.v[jid])
            out.append((jid, oMi, point, vw.linear + cross(vw.angular, point)))
        return out

    def modal_force(self, mode: int | None, point: np.ndarray, vel: np.ndarray) -> np.ndarray:
        """Ground force of one wheel in a fixed mode (None: the law itself, as in chatter)."""
        m = self.m
        if mode is None:  # chatter fallback: the law with its own sign tests
            return m.ground_force(point, vel)
        if mode == FREE:
            return np.zeros(3)
        fz = m.normal_force(point[2] - m.ground, vel[2]) if mode == CONTACT else 0.0
        return np.array([*m.tangential_force(vel, fz), fz])

    def rhs(self, t: float, y: np.ndarray, modes: Sequence[int] | None) -> np.ndarray:
        """y' of the free-flyer state with every wheel in its mode (modes None: the law itself)."""
        self.nfev += 1
        m = self.m
        q, v, qddj = self._config(t, y)
        fext = [pin.Force.Zero() for _ in range(m.model.njoints)]
        for n, (jid, oMi, point, vel) in enumerate(self.contacts(q, v)):
            f = self.modal_force(None if modes is None else modes[n], point, vel)
            fext[jid] = oMi.actInv(pin.Force(f, cross(point, f)))
        a = np.concatenate([np.zeros(6), qddj])
        tau0 = pin.rnea(m.model, m.data, q, v, a, fext)
        M = pin.crba(m.model, m.data, q)
        Mbb = np.triu(M[:6, :6]) + np.triu(M[:6, :6], 1).T
        a_b = -np.linalg.solve(Mbb, tau0[:6])
        quat = q[3:7]
        R = quat_to_matrix(quat)
        w = y[10:13]
        # quat' = 1/2 quat (x) (0, w), coefficients (x, y, z, w)
        qv, qw = quat[:3], quat[3]
        dquat = 0.5 * np.concatenate([qw * w + cross(qv, w), [-np.dot(qv, w)]])
        return np.concatenate([R @ y[7:10], dquat, a_b])

    # --- switching surfaces ----------------------------------------------------------------
    def _surfaces(self, t: float, y: np.ndarray) -> list[tuple[float, float]]:
        """Per leg: (rim height above ground, unclamped normal force)."""
        key = (t, y.tobytes())
        if self._surf_cache[0] == key:
            return self._surf_cache[1]
        q, v, _ = self._config(t, y)
        m = self.m
        val = [
            (point[2] - m.ground, m.normal_force(point[2] - m.ground, vel[2]))
            for _, _, point, vel in self.contacts(q, v)
        ]
        self._surf_cache = (key, val)
        return val

    def initial_modes(self, t: float, y: np.ndarray) -> list[int]:
        """Each wheel's mode at (t, y), from which side of its switching surfaces it is on."""
        modes = []
        for z, fz in self._surfaces(t, y):
            if z > 0:
                modes.append(FREE)
            elif fz >= 0 or not self.m.no_adhesion:
                modes.append(CONTACT)
            else:
                modes.append(CLAMPED)
        return modes

    def _events(
        self, t0: float, y0: np.ndarray, modes: Sequence[int]
    ) -> tuple[list[Callable[..., float]], list[tuple[int, str]]]:
        """Terminal events for the modes valid from (t0, y0). Each surface g is shifted by
        a tiny offset so that g(t0) lies strictly on the side it leaves from (right after a
        located switch g(t0) is ~0 of either sign, and scipy only sees sign changes)."""
        g0 = self._surfaces(t0, y0)
        events, meaning = [], []
        for n, mode in enumerate(modes):
            kinds = ["z"] + (["f"] if mode != FREE and self.m.no_adhesion else [])
            for kind in kinds:
                c = 0 if kind == "z" else 1
                if kind == "z":
                    d = -1.0 if mode == FREE else 1.0
                else:
                    d = -1.0 if mode == CONTACT else 1.0
                delta = 1e-14 if kind == "z" else 1e-9
                offset = d * (max(d * g0[n][c], 0.0) + delta)

                def ev(t, y, *_, n=n, c=c, offset=offset):
                    return self._surfaces(t, y)[n][c] - offset

                ev.terminal = True
                ev.direction = d
                events.append(ev)
                meaning.append((n, kind))
        return events, meaning

    def simulate(
        self,
        t_out: ArrayLike,
        y0: ArrayLike,
        rtol: float = 1e-10,
        atol: float = 1e-12,
        max_step: float = 1e-3,
        method: str = "DOP853",
        split_at_nodes: bool = False,
    ) -> Trajectory:
        """Hybrid integration from t_out[0] to t_out[-1], restarted at every located contact
        switch. split_at_nodes also restarts at every interpolation node (the prescribed qdd
        is only C0 in time there); measured: no accuracy gain (the node kinks are
        negligible) at twice the cost, as the steps are limited by the contact dynamics."""
        t_out = np.asarray(t_out, float)
        t0, t_end = float(t_out[0]), float(t_out[-1])
        y = np.asarray(y0, float).copy()
        modes = self.initial_modes(t0, y)
        ys = np.full((len(t_out), 13), np.nan)
        ys[0] = y
        nodes = self.motion.t[(self.motion.t > t0) & (self.motion.t < t_end)] if split_at_nodes else []
        stops = list(nodes) + [t_end]
        switches, segments, t, chatter = [], 0, t0, []
        first_step = self.first_step
        for stop in stops:
            while t < stop:
                recent = [sw for sw in switches if sw[0] > t - CHATTER_WINDOW]
                if len(recent) > CHATTER_SWITCHES:
                    # Accumulating switches (the left leg's liftoff chatters towards a Zeno
                    # point): integrate CHATTER_SPAN through the discontinuous law with its own
                    # sign tests, without events, then resume the event-located integration.
                    t1 = min(t + CHATTER_SPAN, stop)
                    mask = (t_out > t) & (t_out <= t1)
                    t_eval = np.union1d(t_out[mask], [t1])
                    sol = solve_ivp(
                        self.rhs,
                        (t, t1),
                        y,
                        method="DOP853",
                        rtol=rtol,
                        atol=atol,
                        max_step=max_step,
                        t_eval=t_eval,
                        args=(None,),
                    )
                    if sol.status != 0:
                        raise RuntimeError(f"solve_ivp failed at t = {sol.t[-1]!r}: {sol.message}")
                    keep = np.isin(sol.t, t_out[mask])
                    ys[np.flatnonzero(mask)] = np.asarray(sol.y).T[keep]
                    chatter.append((t, t1))
                    t, y = t1, np.asarray(sol.y)[:, -1].copy()
                    new_modes = self.initial_modes(t, y)
                    for n in range(3):
                        if new_modes[n] != modes[n]:
                            switches.append((t, LEGS[n], modes[n], new_modes[n]))
                    modes = new_modes
                    segments += 1
                    continue
                events, meaning = self._events(t, y, modes)
                mask = (t_out > t) & (t_out <= stop)
                sol = solve_ivp(
                    self.rhs,
                    (t, stop),
                    y,
                    method=method,
                    rtol=rtol,
                    atol=atol,
                    max_step=max_step,
                    t_eval=t_out[mask],
                    events=events,
                    args=(tuple(modes),),
                    first_step=None if first_step is None else min(first_step, stop - t),
                )
                segments += 1
                if sol.status == -1:
                    raise RuntimeError(f"solve_ivp failed at t = {sol.t[-1]!r}: {sol.message}")
                if len(sol.t):
                    ys[np.flatnonzero(mask)[: len(sol.t)]] = np.asarray(sol.y).T
                if sol.status == 0:
                    if not (len(sol.t) and sol.t[-1] == stop):
                        raise RuntimeError(f"segment end {stop!r} is not an output time")
                    t, y = stop, np.asarray(sol.y)[:, -1].copy()
                    break
                fired = [e for e in range(len(events)) if len(sol.t_events[e])]
                e = min(fired, key=lambda e: sol.t_events[e][0])
                t, y = float(sol.t_events[e][0]), sol.y_events[e][0].copy()
                n, kind = meaning[e]
                old = modes[n]
                if kind == "z":
                    new = CONTACT if old == FREE else FREE
                else:
                    new = CLAMPED if old == CONTACT else CONTACT
                modes[n] = new
                switches.append((t, LEGS[n], old, new))
        return Trajectory(t_out, ys, switches, self.nfev, segments, chatter)

    # --- outputs ---------------------------------------------------------------------------
    def state(self, run: Run, k: int, yk: np.ndarray) -> State:
        """The reference platform state yk with the FMU's joint samples k, in FMU conventions."""
        R = quat_to_matrix(yk[3:7])

        def per_joint(what: str) -> np.ndarray:
            return np.array([[run[f"leg[{i}].joint[{j}].{what}"][k] for j in LINKS] for i in LEGS])

        return State(
            position=yk[:3].copy(),
            euler=matrix_to_euler(R),
            velocity=R @ yk[7:10],
            omega=R @ yk[10:13],
            q=per_joint("q"),
            qd=per_joint("qd"),
            qdd=per_joint("qdd"),
        )

    def outputs(self, run: Run, traj: Trajectory) -> dict[str, np.ndarray]:
        """name -> array of reference values at the output times (torques, contact forces,
        contact points, platform position and Euler angles)."""
        n = len(traj.t)
        ref: dict[str, np.ndarray] = {}

        def put(name: str, k: int, val: float) -> None:
            ref.setdefault(name, np.full(n, np.nan))[k] = val

        for k in range(n):
            if np.isnan(traj.y[k, 0]):
                continue
            s = self.state(run, k, traj.y[k])
            r = self.m.evaluate(s)
            for a, i in enumerate(LEGS):
                for c, ax in enumerate("xyz"):
                    put(f"leg[{i}].contact.f{ax}", k, r.force[a, c])
                    put(f"leg[{i}].foot.{ax}", k, r.foot[a, c])
                for b, j in enumerate(LINKS):
                    put(f"leg[{i}].joint[{j}].tau", k, r.tau[a, b])
            for c, ax in enumerate("xyz"):
                put(f"body.{ax}", k, s.position[c])
            for c, name in enumerate(("roll", "pitch", "yaw")):
                put(f"body.{name}", k, s.euler[c])
        return ref


def grid_events(t: np.ndarray, fz: np.ndarray, min_swing: float = 0.020) -> tuple[float | None, float | None]:
    """(liftoff, landing) as test_paper_events.py defines them on an output grid: first sample
    with fz == 0, then first sample with fz > 0 at least min_swing later."""
    contact = fz > 0
    off = np.flatnonzero(~contact)
    if not off.size:
        return None, None
    lift = float(t[off[0]])
    on = np.flatnonzero(contact & (t >= lift + min_swing - 1e-9))
    return lift, (float(t[on[0]]) if on.size else None)


def exact_events(switches: Sequence[Switch], leg: int, min_swing: float = 0.020) -> tuple[float | None, float | None]:
    """(liftoff, landing) from the located mode switches: first leaving CONTACT (Fz reaches 0),
    then first entering CONTACT (Fz > 0 again) at least min_swing later."""
    lift = next((t for t, i, old, new in switches if i == leg and old == CONTACT), None)
    if lift is None:
        return None, None
    land = next((t for t, i, old, new in switches if i == leg and new == CONTACT and t >= lift + min_swing), None)
    return lift, land
