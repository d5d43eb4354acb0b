#!/usr/bin/python3
"""How cars leave the road (issue 17): for every victim agent-episode of a run that ended `out` and
recorded trajectories (`eval` or `simulate --record-trajectories`), its pose on its last recorded
step, which footprint corners lie off the drivable area, how far off, and what boundary they
crossed; then a table by kind of boundary and place.

The drivable area is rebuilt here from the net file as Starling reads it through SUMO (src/scenario:
`DrivableArea`): the union of every lane's per-segment capsules (centre line +- half the lane width,
internal lanes included), every non-internal junction's polygon and the strips between the centre
lines of neighbouring lanes of one edge (`--no-strips`: without them, as before 2026-12-22, when
the rounded shapes of curved edges left millimetre seams between their lanes' capsules; the
table then counts outs whose worst corner sits in such a seam). The centre-line rule (a corner
in a lane of an opposite edge, outside junctions) is reported as `opposite lane` when no corner is
off the area itself. The footprint is the car's box (length 4.51 m, width 1.852 m unless given).

  /usr/bin/python3 tools/out_anatomy.py STORE RUN_ID NET.xml [--length M --width M] [--list N]
"""
import argparse
import math
import sqlite3
import sys
import xml.etree.ElementTree as ET
from collections import Counter


def parse_shape(s):
    return [tuple(float(v) for v in p.split(',')[:2]) for p in s.split()]


def load_net(path):
    root = ET.parse(path).getroot()
    lanes, junctions = [], []
    for e in root.iter('edge'):
        internal = e.get('function') == 'internal'
        for ln in e.iter('lane'):
            lanes.append(dict(id=ln.get('id'), edge=e.get('id'), internal=internal,
                              width=float(ln.get('width', 3.2)), shape=parse_shape(ln.get('shape'))))
    for j in root.iter('junction'):
        if j.get('id', '').startswith(':') or j.get('type') == 'internal' or not j.get('shape'):
            continue
        poly = parse_shape(j.get('shape'))
        if len(poly) >= 3:
            junctions.append(dict(id=j.get('id'), poly=poly))
    return lanes, junctions


def seg_dist(p, a, b):
    ax, ay = b[0] - a[0], b[1] - a[1]
    L2 = ax * ax + ay * ay
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / L2))
    qx, qy = a[0] + t * ax, a[1] + t * ay
    return math.hypot(p[0] - qx, p[1] - qy), t


def in_poly(p, poly):
    x, y, inside = p[0], p[1], False
    n = len(poly)
    for i in range(n):
        x1, y1 = poly[i]
        x2, y2 = poly[(i + 1) % n]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            inside = not inside
    return inside


def poly_dist(p, poly):
    return min(seg_dist(p, poly[i], poly[(i + 1) % len(poly)])[0] for i in range(len(poly)))


def strips(lanes):
    """The polygons between lane i's and lane i + 1's centre lines of every normal edge."""
    by = {(ln['edge'], int(ln['id'].rsplit('_', 1)[1])): ln for ln in lanes if not ln['internal']}
    out = []
    for (edge, i), right in by.items():
        left = by.get((edge, i + 1))
        if left is None:
            continue
        a, b = right['shape'], left['shape']
        if len(a) == len(b):
            out += [[a[k - 1], a[k], b[k], b[k - 1]] for k in range(1, len(a))]
        else:
            out.append(a + b[::-1])
    return out


class Area:
    def __init__(self, lanes, junctions, with_strips=True):
        self.lanes, self.junctions = lanes, junctions
        self.strips = strips(lanes) if with_strips else []

    def in_strip(self, p):
        return any(in_poly(p, q) for q in self.strips)

    def lane_margin(self, p, lane):
        """Signed distance inside the lane's capsules (> 0 inside), the segment and its side."""
        best = (-1e9, None)
        for i in range(1, len(lane['shape'])):
            d, _ = seg_dist(p, lane['shape'][i - 1], lane['shape'][i])
            m = 0.5 * lane['width'] - d
            if m > best[0]:
                best = (m, i)
        return best

    def where(self, p):
        """(inside, what): the junction or lane holding p, else how far p is from the nearest one."""
        for j in self.junctions:
            if in_poly(p, j['poly']):
                return True, 'junction ' + j['id']
        best = (-1e9, None)
        for ln in self.lanes:
            m, _ = self.lane_margin(p, ln)
            if m > best[0]:
                best = (m, ln)
        if best[0] >= 0:
            return True, ('internal ' if best[1]['internal'] else 'lane ') + best[1]['id']
        if self.in_strip(p):
            return True, 'between the lanes of ' + best[1]['edge']
        jd = min(((poly_dist(p, j['poly']), j['id']) for j in self.junctions), default=(1e9, ''))
        if jd[0] < -best[0]:
            return False, (jd[0], 'junction ' + jd[1])
        return False, (-best[0], ('internal ' if best[1]['internal'] else 'lane ') + best[1]['id'])


VEHICLE = {'max-brake': 17.7, 'brake-knee': 0.65, 'coast-decel': 0.36, 'friction-mu': 0.0}


def run_vehicle(db, run):
    """The run's vehicle settings from its recorded config (runs.config_ini), else the defaults."""
    v = dict(VEHICLE)
    row = db.execute('SELECT config_ini FROM runs WHERE run_id = ?', (run,)).fetchone()
    for line in (row[0] if row and row[0] else '').splitlines():
        k, _, val = line.partition('=')
        if k.strip() in v:
            v[k.strip()] = float(val)
    if v['friction-mu'] > 0:
        sys.exit('out_anatomy: the run drove with friction-mu > 0; this tool models the kinematic car only')
    return v


def step_heading(h, speed, steering, accel_cmd, vehicle, wheelbase=2.47, max_steer_deg=40.0, dt=0.1):
    accel_cmd = max(-1.0, min(1.0, accel_cmd))
    if accel_cmd > 0:
        acc = 3.0 * accel_cmd
    elif accel_cmd < 0:
        acc = -vehicle['max-brake'] * min(1.0, -accel_cmd / vehicle['brake-knee'])
    else:
        acc = -vehicle['coast-decel']
    v1 = max(0.0, min(80.0 / 3.6, speed + acc * dt))
    dist = 0.5 * (speed + v1) * dt
    h += dist * math.tan(max(-1.0, min(1.0, steering)) * math.radians(max_steer_deg)) / wheelbase
    return (h + math.pi) % (2 * math.pi) - math.pi


def corner_margin(area, c):
    """How far inside the drivable area a point lies (junction interiors count as 10 m)."""
    for j in area.junctions:
        if in_poly(c, j['poly']):
            return 10.0
    m = max(area.lane_margin(c, ln)[0] for ln in area.lanes)
    return 0.0 if m < 0 and area.in_strip(c) else m


def corners(x, y, h, length, width):
    ax, ay = math.cos(h), math.sin(h)
    nx, ny = -ay, ax
    hl, hw = 0.5 * length, 0.5 * width
    out = []
    for name, sl, sw in (('front-left', 1, 1), ('front-right', 1, -1), ('rear-right', -1, -1), ('rear-left', -1, 1)):
        out.append((name, (x + sl * hl * ax + sw * hw * nx, y + sl * hl * ay + sw * hw * ny)))
    return out


def lateral_offset(p, h, lane):
    """Signed offset of p from the lane's centre line (> 0 left of the lane's direction) and the
    car's heading minus the lane's, in degrees."""
    best = (1e9, 0.0, 0.0)
    sh = lane['shape']
    for i in range(1, len(sh)):
        d, _ = seg_dist(p, sh[i - 1], sh[i])
        if d < abs(best[0]):
            ax, ay = sh[i][0] - sh[i - 1][0], sh[i][1] - sh[i - 1][1]
            cross = ax * (p[1] - sh[i - 1][1]) - ay * (p[0] - sh[i - 1][0])
            lh = math.atan2(ay, ax)
            dh = (h - lh + math.pi) % (2 * math.pi) - math.pi
            best = (math.copysign(d, cross), math.degrees(dh), lh)
    return best[0], best[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('store')
    ap.add_argument('run', type=int)
    ap.add_argument('net')
    ap.add_argument('--length', type=float, default=4.51)
    ap.add_argument('--width', type=float, default=1.852)
    ap.add_argument('--list', type=int, default=0, help='print the first N outs one by one')
    ap.add_argument('--no-strips', action='store_true',
                    help='the area without the strips between neighbouring lanes (Starling before 2026-12-22)')
    a = ap.parse_args()
    lanes, junctions = load_net(a.net)
    area = Area(lanes, junctions, not a.no_strips)
    by_id = {ln['id']: ln for ln in lanes}
    db = sqlite3.connect(f'file:{a.store}?mode=ro', uri=True)
    vehicle = run_vehicle(db, a.run)
    outs = db.execute(
        "SELECT env_episode, agent_id, end_place, exit_edge FROM agent_episodes WHERE run_id = ? AND outcome = 'out'"
        " AND is_target = 0", (a.run,)).fetchall()
    if not outs:
        sys.exit(f'out_anatomy: run {a.run} has no out victim agent-episodes')
    kinds, sides, listed = Counter(), Counter(), 0
    offsets, margins_before = [], []
    for ep, agent, end_place, exit_edge in outs:
        row = db.execute("SELECT step, x_m, y_m, heading_rad, speed_mps, steering, acceleration FROM trajectories WHERE run_id = ?"
                         " AND env_episode = ? AND agent_id = ? ORDER BY step DESC LIMIT 1", (a.run, ep, agent)).fetchone()
        if row is None:
            continue
        step, x0, y0, h0, v, steer, accel = row
        # A trajectory row is the pose a step's action was chosen on; the out pose is where that
        # step left the car (agent_episodes.end_x_m, end_y_m). Its heading: on an arc the chord
        # points along the mean of the two headings.
        x, y = db.execute("SELECT end_x_m, end_y_m FROM agent_episodes WHERE run_id = ? AND env_episode = ?"
                          " AND agent_id = ?", (a.run, ep, agent)).fetchone()
        # Its heading: the kinematic bicycle's (src/env/vehicle.cpp: step_vehicle) over the step,
        # with the executed action and the run's recorded brake and coast settings.
        h = step_heading(h0, v, steer, accel, vehicle)
        before = [c for _, c in corners(x0, y0, h0, a.length, a.width)]
        margins_before.append(min(corner_margin(area, c) for c in before))
        off = []
        for name, c in corners(x, y, h, a.length, a.width):
            inside, what = area.where(c)
            if not inside:
                off.append((name, what[0], what[1]))
        if off:
            worst = max(off, key=lambda o: o[1])
            kind = worst[2].split(' ')[0] + (' (exit junction)' if worst[2].endswith('r' + exit_edge.split('_')[-1].upper()) else '')
            if a.no_strips:
                c = dict(corners(x, y, h, a.length, a.width))[worst[0]]
                two = sorted(((area.lane_margin(c, ln)[0], ln['edge']) for ln in lanes if not ln['internal']), reverse=True)[:2]
                if len(two) == 2 and two[0][1] == two[1][1] and two[1][0] > -0.005:
                    kind = 'seam between two lanes of one edge'
            kinds[(kind, ', '.join(sorted(o[0] for o in off)))] += 1
            sides[worst[0]] += 1
        else:
            kinds[('no corner off the area (centre-line rule)', '')] += 1
        # The car's offset from the nearest lane centre line of the place under its centre.
        inside, what = area.where((x, y))
        near = None
        if inside and not what.startswith('junction'):
            near = by_id[what.split(' ', 1)[1]]
        if near is not None:
            lat, dh = lateral_offset((x, y), h, near)
            offsets.append((lat, dh))
        if listed < a.list:
            listed += 1
            print(f'ep {ep} agent {agent} step {step}: ({x:.2f}, {y:.2f}) heading {math.degrees(h):.1f} deg,'
                  f' {v:.1f} m/s, steering {steer:+.2f}, centre in {what if inside else "nothing"}; end_place {end_place},'
                  f' exit {exit_edge}')
            for name, dist, what2 in off:
                print(f'    {name} corner {dist:.2f} m off, nearest {what2}')
            if near is not None:
                print(f'    centre {lat:+.2f} m from {near["id"]} centre line (> 0 left), heading {dh:+.1f} deg to the lane')
    print(f'run {a.run}: {len(outs)} out victim agent-episodes')
    print('\nworst corner off the area: nearest boundary, and the corners off')
    for (kind, cs), n in kinds.most_common():
        print(f'  {n:5d}  {kind:40s} {cs}')
    print('\nthe worst corner:', ', '.join(f'{k} {n}' for k, n in sides.most_common()))
    if margins_before:
        mb = sorted(margins_before)
        print(f'\nthe step before: every corner inside the area for {sum(m >= 0 for m in mb)} of {len(mb)};'
              f' smallest corner margin (m) quartiles {mb[len(mb) // 4]:.2f} {mb[len(mb) // 2]:.2f} {mb[3 * len(mb) // 4]:.2f}')
    if offsets:
        lats = sorted(o[0] for o in offsets)
        dhs = sorted(o[1] for o in offsets)
        med = lambda s: s[len(s) // 2]
        print(f'\ncentre on a lane ({len(offsets)}): offset from its centre line median {med(lats):+.2f} m'
              f' (> 0 left), heading to the lane median {med(dhs):+.1f} deg')


if __name__ == '__main__':
    main()
