"""Pointwise Pinocchio check of the wheel joint (joint 4): the robot rebuilt in Pinocchio with a
continuous joint per wheel (JointModelRUBZ about the z axis of link 3's distal frame, at its
origin), carrying the wheel disc as a body of its own, and each link 3 without its disc. TriWheel
keeps the disc inside link 3's lumped inertia and adds only the spin's terms; here the disc is a
separate body on a real joint, so the two formulations are independent.

`cargo run --release --example wheel_states` gives random states (platform pose and twist, the
nine leg joints' and the three wheels' q, qd, qdd), the ground force TriWheel's law puts on each
wheel at its rim point (applied here as an external force on the wheel body), and TriWheel's
torques and platform acceleration. The floating-base inverse dynamics of docs/dynamics.md §1.3:

    tau0 = rnea(q, v, [0_6, qdd], f_ext);  M = crba(q)
    a_b  = -M_bb^-1 tau0[:6];  tau = tau0[6:] + M_jb a_b

Torques (joints 1-3 and 4) must agree to 1e-8 (relative to max(1, |tau|)), the platform
acceleration likewise.
"""

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

ROOT = Path(__file__).resolve().parent.parent
TOL = 1e-8


def rot_x(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_z(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def matrix(flat) -> np.ndarray:
    return np.asarray(flat, float).reshape(3, 3).T


@pytest.fixture(scope="module")
def states():
    cmd = ["cargo", "run", "--quiet", "--release", "--example", "wheel_states"]
    out = subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True, env=os.environ).stdout
    return json.loads(out)


def build(data):
    model = pin.Model()
    model.gravity = pin.Motion(np.array([0.0, 0.0, -data["gravity"]]), np.zeros(3))
    pl = data["platform"]
    base = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "platform")
    model.appendBodyToJoint(
        base, pin.Inertia(pl["mass"], np.array(pl["com"]), matrix(pl["inertia"])), pin.SE3.Identity()
    )
    w = data["wheel"]
    disc = pin.Inertia(w["mass"], np.zeros(3), np.diag([w["diametral"], w["diametral"], w["axial"]]))
    wheels = []
    for n, leg in enumerate(data["legs"]):
        parent = base
        placement = pin.SE3(np.eye(3), np.array(leg["mount"], float))
        for j, link in enumerate(leg["links"]):
            offset, d, a, alpha = link["dh"]
            placement = placement * pin.SE3(rot_z(offset), np.zeros(3))
            jid = model.addJoint(parent, pin.JointModelRZ(), placement, f"leg{n + 1}_joint{j + 1}")
            dj = pin.SE3(rot_x(alpha), np.array([a, 0.0, d]))
            body = pin.Inertia(link["mass"], np.array(link["com"], float), matrix(link["inertia"]))
            model.appendBodyToJoint(jid, dj.act(body), pin.SE3.Identity())
            parent, placement = jid, dj
        # Joint 4: the wheel's spin about z of link 3's distal frame, the disc's own body.
        wid = model.addJoint(parent, pin.JointModelRUBZ(), placement, f"leg{n + 1}_wheel")
        model.appendBodyToJoint(wid, disc, pin.SE3.Identity())
        wheels.append(wid)
    assert model.nq == 7 + 3 * 5 and model.nv == 6 + 3 * 4
    return model, wheels


def test_wheel_joint_torques_match_pinocchio(states):
    model, wheels = build(states)
    data = model.createData()
    worst_tau, worst_acc, pressing = 0.0, 0.0, 0
    for s in states["states"]:
        q = [*s["position"], *s["quaternion_xyzw"]]
        v = list(s["twist_body"])
        acc = [0.0] * 6
        for i in range(3):
            q += [*s["q"][i], np.cos(s["wheel"][i][0]), np.sin(s["wheel"][i][0])]
            v += [*s["qd"][i], s["wheel"][i][1]]
            acc += [*s["qdd"][i], s["wheel"][i][2]]
        q, v, acc = np.array(q), np.array(v), np.array(acc)
        pin.forwardKinematics(model, data, q, v)
        fext = [pin.Force.Zero() for _ in range(model.njoints)]
        for i, wid in enumerate(wheels):
            f, point = np.array(s["force"][i]), np.array(s["point"][i])
            pressing += bool(s["active"][i])
            fext[wid] = data.oMi[wid].actInv(pin.Force(f, np.cross(point, f)))
        tau0 = pin.rnea(model, data, q, v, acc, fext).copy()
        M = pin.crba(model, data, q).copy()
        M = np.triu(M) + np.triu(M, 1).T
        a_b = -np.linalg.solve(M[:6, :6], tau0[:6])
        tau = (tau0[6:] + M[6:, :6] @ a_b).reshape(3, 4)
        ours = np.hstack([np.array(s["tau"]), np.array(s["tau_wheel"])[:, None]])
        err = np.abs(tau - ours) / np.maximum(1.0, np.abs(tau))
        worst_tau = max(worst_tau, float(err.max()))
        assert err.max() < TOL, f"torques: Pinocchio {tau}, TriWheel {ours}"
        acc_err = np.abs(a_b - np.array(s["base_acc"])) / np.maximum(1.0, np.abs(a_b))
        worst_acc = max(worst_acc, float(acc_err.max()))
        assert acc_err.max() < TOL, f"platform acceleration: Pinocchio {a_b}, TriWheel {s['base_acc']}"
    assert pressing > 10, f"too few pressing wheels ({pressing}) for the ground force to be checked"
    assert any(abs(w[1]) > 10 for s in states["states"] for w in s["wheel"])
    print(f"worst relative differences: torques {worst_tau:.2e}, platform acceleration {worst_acc:.2e}")
