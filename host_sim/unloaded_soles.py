#!/usr/bin/env python3
# How long a wbc-sim walk leaves a landed sole unloaded: the samples of
# controller.csv in which a sole is in full contact (contact mode 0, its WBC
# contact ramp above 0.02) while the QP commands it less than THRESHOLD N,
# and the longest such stretch, up to the fall (summary.json). A landed sole
# at ~0 N hovers and spins (docs/unmodelled-terrain.md, "A floor under the
# normal force"). fz_cmd is the world-z force: a tilted sole held at a 20 N
# floor reads a little under 20. Host-only tool.
# usage: host_sim/unloaded_soles.py DIR [THRESHOLD_N=20] [DIR...]
import csv, json, sys

args = sys.argv[1:]
threshold = 20.0
if len(args) >= 2:
    try:
        threshold = float(args[1])
        args = args[:1] + args[2:]
    except ValueError:
        pass
if not args:
    sys.exit(__doc__ or "usage: unloaded_soles.py DIR [THRESHOLD_N] [DIR...]")
for run in args:
    rows = list(csv.DictReader(open(run + '/controller.csv')))
    fall = json.load(open(run + '/summary.json')).get('fall_time_s') or float('inf')
    period = float(rows[1]['t_s']) - float(rows[0]['t_s']) if len(rows) > 1 else 0.0
    total, longest = 0, (0, 0.0, '')
    for side in 'lr':
        stretch, start = 0, 0.0
        for r in rows:
            t = float(r['t_s'])
            if t > fall:
                break
            unloaded = (r['mode'] == '1' and r[side + '_contact_mode'] == '0' and float(r[side + '_ramp']) > 0.02
                        and float(r[side + '_fz_cmd']) < threshold)
            if unloaded:
                start = t if stretch == 0 else start
                stretch += 1
                total += 1
                if stretch > longest[0]:
                    longest = (stretch, start, side)
            else:
                stretch = 0
    print(f"{run}: {total} samples under {threshold:g} N; longest {1000 * longest[0] * period:.0f} ms"
          + (f" from {longest[1]:.2f} s ({longest[2]} sole)" if longest[0] else ""))
