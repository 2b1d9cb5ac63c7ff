#!/usr/bin/env python3
# Breaks a wbc-sim run's CoP tracking error (cop_tracking_error_m: the CoP of
# the QP's commanded contact wrenches, relative to the controller's mid-soles,
# against the measured total CoP relative to the true mid-soles) down by
# phase (single / double support, the first 50 ms after a heel strike, the
# last 50 ms before one, 100 ms either side of a lift-off, the walk's start,
# the walk outside the heel strikes' impact windows), by axis, into the force distribution between the
# feet and each sole's own CoP, and by time lag (measured CoP shifted by
# 0..80 ms). Host-only tool, docs/balance-walking.md ("CoP tracking").
# usage: host_sim/cop_breakdown.py DIR   (DIR: a wbc-sim --out with log.csv
#        and controller.csv of the whole-body controller)
# The per-foot split assumes a straight walk (sole yaw ~ 0): the commanded
# per-sole CoP is in sole axes and is put on the true sole.
import csv, sys, math
d = sys.argv[1]
L = list(csv.DictReader(open(d + '/log.csv')))
C = list(csv.DictReader(open(d + '/controller.csv')))
f = lambda r, k: float(r[k])
n = min(len(L), len(C))
rows = []
for i in range(n):
    l, c = L[i], C[i]
    assert abs(f(l, 't_s') - f(c, 't_s')) < 1e-6
    if f(l, 't_s') < 0.5: continue
    cx, cy = f(c, 'cop_cmd_rel_x'), f(c, 'cop_cmd_rel_y')
    fz = f(l, 'l_fz') + f(l, 'r_fz')
    if not (math.isfinite(cx) and math.isfinite(cy)) or fz <= 20: continue
    mid = (0.5 * (f(l, 'l_foot_x') + f(l, 'r_foot_x')), 0.5 * (f(l, 'l_foot_y') + f(l, 'r_foot_y')))
    mx, my = f(l, 'cop_x') - mid[0], f(l, 'cop_y') - mid[1]
    rows.append(dict(t=f(l, 't_s'), l=l, c=c, ex=mx - cx, ey=my - cy, mx=mx, my=my, cx=cx, cy=cy, mid=mid))
# heel strikes: step counter increments
hs = []
prev = None
for i in range(n):
    s = f(C[i], 'step')
    if prev is not None and s > prev and f(C[i], 'mode') > 0: hs.append(f(C[i], 't_s'))
    prev = s
def stats(sel, name):
    if not sel: print(f'{name:28s} n=0'); return
    e = [math.hypot(r['ex'], r['ey']) for r in sel]
    rx = math.sqrt(sum(r['ex']**2 for r in sel) / len(sel)); ry = math.sqrt(sum(r['ey']**2 for r in sel) / len(sel))
    print(f"{name:28s} n={len(sel):5d} max={1e3*max(e):6.1f} rms={1e3*math.sqrt(sum(x*x for x in e)/len(e)):6.1f} rms_x={1e3*rx:6.1f} rms_y={1e3*ry:6.1f} mean_x={1e3*sum(r['ex'] for r in sel)/len(sel):6.1f} mean_y={1e3*sum(r['ey'] for r in sel)/len(sel):6.1f}")
walk = [r for r in rows if f(r['c'], 'mode') > 0]
stand = [r for r in rows if f(r['c'], 'mode') == 0]
after = lambda r, a, b: any(a <= r['t'] - h < b for h in hs)
stats(rows, 'all'); stats(stand, 'stand mode'); stats(walk, 'walk mode')
ss = [r for r in walk if f(r['c'], 'phase') == 2]
ds = [r for r in walk if f(r['c'], 'phase') == 1]
stats(ss, 'single support'); stats(ds, 'double support')
stats([r for r in ds if after(r, 0, 0.05)], 'DS first 50 ms after HS')
stats([r for r in ds if not after(r, 0, 0.05)], 'DS after 50 ms')
stats([r for r in ss if r['t'] > 0 and any(-0.05 <= r['t'] - h < 0 for h in hs)], 'SS last 50 ms before HS')
# Lift-offs (double -> single support) and the walk's start: the transfers'
# own error, the trailing sole's unloading (docs/balance-walking.md, "The
# transfer's weight split (session 11)").
lo = [f(C[i], 't_s') for i in range(1, n) if f(C[i], 'phase') == 2 and f(C[i - 1], 'phase') == 1]
near = lambda r, times, a, b: any(a <= r['t'] - t < b for t in times)
stats([r for r in ds if near(r, lo, -0.1, 0)], 'DS last 100 ms before LO')
stats([r for r in ss if near(r, lo, 0, 0.1)], 'SS first 100 ms after LO')
if walk: stats([r for r in walk if r['t'] - walk[0]['t'] < 0.15], 'walk start, first 150 ms')
print('heel strikes', len(hs), 'lift-offs', len(lo))
# The heel strikes' impacts: from the last tick before the step machine sees
# the strike (the sole already loading) to 50 ms after it. Outside these
# windows, how much of the walk meets Feng's 1 cm.
impact = lambda r: near(r, hs, -0.01, 0.05)
outside = [r for r in walk if not impact(r)]
stats(outside, 'walk outside HS-10..+50 ms')
if walk:
    over = lambda sel: sum(1 for r in sel if math.hypot(r['ex'], r['ey']) > 0.01)
    print(f"samples over 1 cm: {over(walk)} of {len(walk)} in walk mode, {over(outside)} of {len(outside)} outside the impacts")
# force distribution vs per-foot CoP: measured total CoP = sum w_s p_s.
# With commanded per-foot CoP (l_cop_x,.. world) and forces, decompose:
# error = [sum w_m,s p_m,s - sum w_c,s p_c,s]; distribution part: sum (w_m - w_c) p_c ; own-CoP part: sum w_m (p_m - p_c)
def decomp(sel, name):
    ad = ac = 0.0; k = 0; ad2 = ac2 = 0.0
    for r in sel:
        l, c = r['l'], r['c']
        fm = [f(l, 'l_fz'), f(l, 'r_fz')]; fc = [f(c, 'l_fz_cmd'), f(c, 'r_fz_cmd')]
        if sum(fc) <= 20: continue
        pm = []; pc = []
        ok = True
        for s, sd in enumerate('lr'):
            # commanded CoP: sole frame (straight walks: yaw ~ 0), put on the true sole
            pcx, pcy = f(l, sd + '_foot_x') + f(c, sd + '_cop_x'), f(l, sd + '_foot_y') + f(c, sd + '_cop_y')
            if fc[s] < 1: pcx, pcy = f(l, sd + '_foot_x'), f(l, sd + '_foot_y')
            pmx, pmy = f(l, sd + '_cop_x'), f(l, sd + '_cop_y')
            if not math.isfinite(pmx): pmx, pmy = f(l, sd + '_foot_x'), f(l, sd + '_foot_y')
            pm.append((pmx, pmy)); pc.append((pcx, pcy))
        wm = [x / sum(fm) for x in fm]; wc = [max(x, 0) / sum(fc) for x in fc]
        dist = [sum((wm[s] - wc[s]) * pc[s][a] for s in range(2)) for a in range(2)]
        own = [sum(wm[s] * (pm[s][a] - pc[s][a]) for s in range(2)) for a in range(2)]
        ad2 += dist[0]**2 + dist[1]**2; ac2 += own[0]**2 + own[1]**2; k += 1
    if k: print(f'{name:28s} distribution rms={1e3*math.sqrt(ad2/k):6.1f}  own-CoP rms={1e3*math.sqrt(ac2/k):6.1f} (mm)')
decomp(walk, 'walk'); decomp(ss, 'SS'); decomp(ds, 'DS'); decomp([r for r in ds if after(r, 0, 0.05)], 'DS 50ms after HS')
# lag: cross-correlate measured and commanded (relative CoP, walk mode), shift s samples (10 ms each)
for ax in 'xy':
    best = None
    for s in range(-5, 16):
        e = []
        for i in range(len(walk) - 20):
            j = i + s
            if 0 <= j < len(walk) and abs(walk[j]['t'] - walk[i]['t'] - 0.01 * s) < 1e-4:
                e.append(walk[j]['m' + ax] - walk[i]['c' + ax])
        if e:
            rms = math.sqrt(sum(x*x for x in e) / len(e))
            if best is None or rms < best[1]: best = (s, rms)
            if s in (0, 1, 2, 3, 5, 8): print(f'  {ax}: measured at t+{10*s:3d} ms vs cmd at t: rms {1e3*rms:6.1f} mm')
    print(f' axis {ax}: best lag {10*best[0]} ms, rms {1e3*best[1]:.1f} mm')
# frame fairness: estimated vs true mid-soles
em = [math.hypot(0.5*(f(r['c'],'l_sole_x')+f(r['c'],'r_sole_x'))-r['mid'][0], 0.5*(f(r['c'],'l_sole_y')+f(r['c'],'r_sole_y'))-r['mid'][1]) for r in walk]
if em: print(f'estimated - true mid-soles: max {1e3*max(em):.1f} mm')
# the soles' own measured CoP at their toe/heel edge (|x| >= 115 mm of the +-120 mm sole) while loaded > 50 N
for name, sel in (('SS', ss), ('DS', ds)):
    k = e = 0
    for r in sel:
        for sd in 'lr':
            if f(r['l'], sd + '_fz') > 50:
                k += 1
                if abs(f(r['l'], sd + '_cop_x') - f(r['l'], sd + '_foot_x')) >= 0.115: e += 1
    print(f'{name}: loaded-sole samples with the measured CoP at the toe/heel edge: {e} of {k}')
# The commanded CoP's tick-level jitter: its distance from its own 50 ms
# centred mean, and the error against that mean (what a sole can follow).
cx = [f(C[i], 'cop_cmd_rel_x') for i in range(n)]; cy = [f(C[i], 'cop_cmd_rel_y') for i in range(n)]
mx = [f(L[i], 'cop_x') - 0.5 * (f(L[i], 'l_foot_x') + f(L[i], 'r_foot_x')) for i in range(n)]
my = [f(L[i], 'cop_y') - 0.5 * (f(L[i], 'l_foot_y') + f(L[i], 'r_foot_y')) for i in range(n)]
for ph, name in ((2, 'SS'), (1, 'DS')):
    a = []; b = []
    for i in range(2, n - 2):
        if f(C[i], 'mode') < 1 or f(C[i], 'phase') != ph: continue
        if not all(math.isfinite(v) for v in cx[i - 2:i + 3] + cy[i - 2:i + 3]): continue
        sx = sum(cx[i - 2:i + 3]) / 5; sy = sum(cy[i - 2:i + 3]) / 5
        a.append((cx[i] - sx)**2 + (cy[i] - sy)**2); b.append((mx[i] - sx)**2 + (my[i] - sy)**2)
    if a: print(f'{name}: commanded CoP jitter about its 50 ms mean rms {1e3*math.sqrt(sum(a)/len(a)):.1f} mm; measured vs that mean rms {1e3*math.sqrt(sum(b)/len(b)):.1f} mm')
