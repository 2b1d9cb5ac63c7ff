#!/usr/bin/env python3
"""Runs a probe command (argv[1:]) and checks its JSON against the documented
schema (docs/readme-codegen.md) and the physics it must obey: M symmetric with
a positive diagonal, tau = M a + h for the given accelerations, total mass
and CoM consistent with the default robot, Jacobians 6 x nv."""
import json
import subprocess
import sys

out = subprocess.run(sys.argv[1:], check=True, capture_output=True, text=True).stdout
d = json.loads(out)
states_path = sys.argv[-1]
states = json.load(open(states_path))["states"]
nv = d["nv"]
errors = []
def check(ok, what):
    if not ok:
        errors.append(what)
check(d["robot"] == "wbc_default_robot", "robot name")
check(d["nq"] == 37 and nv == 36 and d["floating_base"] is True, "dimensions")
check(len(d["joint_order"]) == 30 and d["joint_order"][3] == "l_knee_pitch", "joint order")
check(set(["l_sole", "r_sole", "l_hand", "torso", "head"]) <= set(d["frames"]), "frames")
check(len(d["states"]) == len(states), "one result per state")
for s, r in zip(states, d["states"]):
    check(abs(r["total_mass"] - 61.1) < 1e-9, "total mass")
    M, h, tau = r["M"], r["h"], r["tau"]
    check(len(M) == nv and all(len(row) == nv for row in M), "M is nv x nv")
    check(all(abs(M[i][j] - M[j][i]) < 1e-9 for i in range(nv) for j in range(nv)), "M symmetric")
    check(all(M[i][i] > 0 for i in range(nv)), "M diagonal positive")
    a = [0.0] * nv
    base = s.get("base", {})
    for k, x in enumerate(base.get("acceleration", [0] * 6)):
        a[k] = x
    for name, j in s.get("joints", {}).items():
        a[6 + d["joint_order"].index(name)] = j.get("a", 0.0)
    Ma_h = [sum(M[i][k] * a[k] for k in range(nv)) + h[i] for i in range(nv)]
    check(max(abs(Ma_h[i] - tau[i]) for i in range(nv)) < 1e-8 * max(1, max(map(abs, tau))), "tau = M a + h")
    check(len(r["bodies"]) == 31 and "l_foot" in r["bodies"], "bodies")
    check(all(len(J) == 6 and len(J[0]) == nv for J in r["jacobians"].values()), "Jacobians 6 x nv")
    # Near-standing: the CoM lies a little above the pelvis origin.
    check(-0.2 < r["com"][2] - r["bodies"]["pelvis"]["position"][2] < 0.4, "CoM height above the pelvis")
if errors:
    print("probe output fails:", ", ".join(errors))
    sys.exit(1)
print("probe output ok:", len(d["states"]), "states")
