#!/usr/bin/env python3
# How wbc-sim walks land: for each landing (a sole's WBC contact ramp leaving
# 0, in controller.csv) before the fall (summary.json), the landing sole's
# largest friction use max(|fx|, |fy|) / (mu fz) over the next WINDOW_S of
# the commanded wrench, and whether its CoP sat in a corner of the CoP box.
# A landing is "saturated" at a use of 0.98 or more. fx, fy, fz are the
# world-axis forces controller.csv logs, so on a tilted sole the use can
# read above 1. For a run that fell it also prints its last landing before
# the fall; the totals compare the runs that stood with those that fell
# (docs/unmodelled-terrain.md, "What holds a landing sole in its corner").
# Host-only tool.
# usage: host_sim/landing_friction.py [--mu 0.7] [--corner X,Y] [--window S] DIR [DIR...]
#   --corner: |CoP x| and |CoP y| (m) beyond which a CoP counts as in a corner;
#   the default robot's CoP box is its 0.24 x 0.12 m sole less the 1 cm
#   cop_margin, so 0.109,0.049.
import argparse, csv, json, os, sys

parser = argparse.ArgumentParser(description="friction use and CoP corners of a wbc-sim walk's landings")
parser.add_argument("--mu", type=float, default=0.7, help="the contacts' friction coefficient (controller.yaml)")
parser.add_argument("--corner", default="0.109,0.049", help="|cop x|,|cop y| (m) of a corner")
parser.add_argument("--window", type=float, default=0.06, help="seconds after the landing to look at")
parser.add_argument("runs", nargs="+", help="wbc-sim output directories")
args = parser.parse_args()
corner_x, corner_y = (float(v) for v in args.corner.split(","))


def landings(rows, fall_s):
    out = []
    period = float(rows[1]["t_s"]) - float(rows[0]["t_s"]) if len(rows) > 1 else 0.01
    span = max(1, int(round(args.window / period)) + 1)
    for side in "lr":
        previous = 0.0
        for i, r in enumerate(rows):
            ramp = float(r[side + "_ramp"])
            t = float(r["t_s"])
            if previous == 0.0 and ramp > 0.0 and t < fall_s:
                use, in_corner = 0.0, False
                for w in rows[i:i + span]:
                    fz = float(w[side + "_fz_cmd"])
                    if fz > 1.0:
                        use = max(use, max(abs(float(w[side + "_fx_cmd"])), abs(float(w[side + "_fy_cmd"]))) / (args.mu * fz))
                    if abs(float(w[side + "_cop_x"])) > corner_x and abs(float(w[side + "_cop_y"])) > corner_y:
                        in_corner = True
                out.append((t, side, use, in_corner))
            previous = ramp
    return sorted(out)


totals = {False: [0, 0, 0, 0], True: [0, 0, 0, 0]}  # runs, landings, saturated, in a corner
last_saturated, falls = 0, 0
for run in args.runs:
    if not (os.path.exists(run + "/controller.csv") and os.path.exists(run + "/summary.json")):
        print(f"{run}: no controller.csv or summary.json (an unfinished run?), skipped", file=sys.stderr)
        continue
    rows = list(csv.DictReader(open(run + "/controller.csv")))
    summary = json.load(open(run + "/summary.json"))
    fell = bool(summary["fell"])
    fall_s = summary.get("fall_time_s") if fell else float("inf")
    found = landings(rows, fall_s)
    saturated = sum(1 for l in found if l[2] >= 0.98)
    corners = sum(1 for l in found if l[3])
    t = totals[fell]
    t[0] += 1
    t[1] += len(found)
    t[2] += saturated
    t[3] += corners
    line = f"{run}: fell={fell} landings={len(found)} saturated={saturated} corner={corners}"
    if fell and found:
        falls += 1
        t0, side, use, in_corner = found[-1]
        last_saturated += use >= 0.98
        line += f"; last landing {t0:.2f} s ({side}) use {use:.2f} corner {in_corner}, fall {fall_s:.2f} s"
    print(line)
for fell in (False, True):
    runs, n, s, c = totals[fell]
    if runs:
        print(f"runs that {'fell' if fell else 'stood'}: {runs}, landings {n}, saturated {s} ({100.0 * s / max(n, 1):.0f} %),"
              f" in a corner {c} ({100.0 * c / max(n, 1):.0f} %)")
if falls:
    print(f"falls whose last landing was saturated: {last_saturated} of {falls}")
