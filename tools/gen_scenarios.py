#!/usr/bin/env python3
"""Authoring helper: writes the plain-XML sources (.nod/.edg/.con), the .netccfg, the .sumocfg
of the Starling scenarios in sumo_scenarios/. Not needed at build or test time (the generated
files are committed); rerun it only after editing the geometry here, then tools/build_nets.sh.
Standard library only."""
import math
import os
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'sumo_scenarios')
LANE = ' speed="22.22" width="3.5" allow="passenger"'

# Fixed netconvert options shared by every scenario (also written into each .netccfg).
NETCONVERT_OPTIONS = [
    ('processing', 'offset.disable-normalization', 'true'),
    ('processing', 'no-turnarounds.fringe', 'true'),
    ('processing', 'junctions.corner-detail', '5'),
    ('processing', 'roundabouts.guess', 'true'),
    ('processing', 'tls.guess', 'false'),
    ('processing', 'default.lanewidth', '3.5'),
    ('processing', 'default.speed', '22.22'),
    ('report', 'no-warnings', 'false'),
]


def write(path, lines):
    with open(path, 'w') as f:
        f.write('\n'.join(lines) + '\n')


def header(root):
    return ['<?xml version="1.0" encoding="UTF-8"?>']


def netccfg(name):
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           f'<!-- netconvert configuration of scenario {name}; run: netconvert -c {name}.netccfg -->',
           '<configuration>',
           '    <input>',
           f'        <node-files value="{name}.nod.xml"/>',
           f'        <edge-files value="{name}.edg.xml"/>',
           f'        <connection-files value="{name}.con.xml"/>',
           '    </input>',
           '    <output>',
           f'        <output-file value="{name}.net.xml"/>',
           '    </output>']
    sections = []
    for sec, _, _ in NETCONVERT_OPTIONS:
        if sec not in sections:
            sections.append(sec)
    for sec in sections:
        out.append(f'    <{sec}>')
        for s, k, v in NETCONVERT_OPTIONS:
            if s == sec:
                out.append(f'        <{k} value="{v}"/>')
        out.append(f'    </{sec}>')
    out.append('</configuration>')
    return out


def sumocfg(name):
    return ['<?xml version="1.0" encoding="UTF-8"?>',
            '<configuration>',
            '    <input>',
            f'        <net-file value="{name}.net.xml"/>',
            '    </input>',
            '    <time>',
            '        <step-length value="0.1"/>',
            '    </time>',
            '</configuration>']


def emit(name, nodes, edges, cons, extra_edges=()):
    d = os.path.join(ROOT, name)
    os.makedirs(d, exist_ok=True)
    write(os.path.join(d, f'{name}.nod.xml'),
          ['<?xml version="1.0" encoding="UTF-8"?>', '<nodes>'] + ['    ' + n for n in nodes] + ['</nodes>'])
    write(os.path.join(d, f'{name}.edg.xml'),
          ['<?xml version="1.0" encoding="UTF-8"?>', '<edges>'] + ['    ' + e for e in edges]
          + ['    ' + e for e in extra_edges] + ['</edges>'])
    write(os.path.join(d, f'{name}.con.xml'),
          ['<?xml version="1.0" encoding="UTF-8"?>', '<connections>'] + ['    ' + c for c in cons] + ['</connections>'])
    write(os.path.join(d, f'{name}.netccfg'), netccfg(name))
    write(os.path.join(d, f'{name}.sumocfg'), sumocfg(name))


def node(i, x, y, t, extra=''):
    return f'<node id="{i}" x="{x:.2f}" y="{y:.2f}" type="{t}"{extra}/>'


def edge(i, f, t, lanes, extra=''):
    return f'<edge id="{i}" from="{f}" to="{t}" numLanes="{lanes}"{LANE}{extra}/>'


def con(f, t, fl, tl):
    return f'<connection from="{f}" to="{t}" fromLane="{fl}" toLane="{tl}"/>'


# ---------------------------------------------------------------- intersection
def intersection():
    D = 77.0  # leg node distance: 60 m lanes after the junction (7 m half road + 10 m radius) trims them
    legs = {'n': (0, D), 'e': (D, 0), 's': (0, -D), 'w': (-D, 0)}
    nodes = [node('C', 0, 0, 'unregulated', ' radius="10"')]
    edges = []
    for k, (x, y) in legs.items():
        nodes.append(node(k.upper(), x, y, 'dead_end', ' fringe="outer"'))
        edges.append(edge(f'in_{k}', k.upper(), 'C', 2, ' priority="1"'))
        edges.append(edge(f'out_{k}', 'C', k.upper(), 2, ' priority="1"'))
    cons = ['<!-- every incoming lane connects to every outgoing edge: right, straight, left and U-turn;'
            ' U-turns end in the inner lane 1 (a U-turn into the outer lane leaves the road at its end) -->']
    for k in legs:
        for lane in (0, 1):
            for o in legs:
                cons.append(con(f'in_{k}', f'out_{o}', lane, 1 if o == k else lane))
    emit('intersection', nodes, edges, cons)


# ---------------------------------------------------------------- roundabout
# MetaDrive's Roundabout block as the MARL roundabout builds it (MetaDrive 0.2.5, the version CoPO
# pins; docs: sumo_scenarios/README.md, "The roundabout as MetaDrive builds it"):
# marl_inout_roundabout.py:24 exit_length=60, lane_num=2; :59-61 exit_radius=10, inner_radius=30,
# angle=70; lane width 3.5 (metadrive_env.py:28). Per leg, roundabout.py::_create_circular_part
# chains, on the RIGHT lane of the road it starts from, tangent arcs:
#   entry bend   right turn, radius exit_radius, angle (roundabout.py:64)
#   merge arc    left turn, radius (2*lanes-1)*width + inner_radius = 40.5, 2*angle-90 = 50 deg (:56, :92)
#   exit bend    right turn, radius exit_radius, angle, then a straight of exit_length (:118)
#   between arc  left turn from the merge arc's end, radius ((2*lanes-1)*width/2 + exit_radius)
#                / cos(angle) - exit_radius = 34.588, 180-2*angle = 40 deg (:164-169)
# and CreateRoadFrom (create_pg_block_utils.py:104-106) puts the other lane 3.5 m to the left on the
# same centre (radius +3.5 on right turns, -3.5 on left turns). SUMO lane 0 (right) is MetaDrive's
# lane 1 (its right lane), SUMO lane 1 is MetaDrive's lane 0.
RB = dict(exit_length=60.0, exit_radius=10.0, inner_radius=30.0, angle=70.0, lanes=2, width=3.5)
RB_ARC_STEP = 1.0  # degrees between the sampled points of every arc


class Arc:
    """A circular lane centre: centre c, radius r, start angle a0 (deg, of the point seen from c),
    signed sweep (deg, > 0 counterclockwise = left turn)."""

    def __init__(self, c, r, a0, sweep):
        self.c, self.r, self.a0, self.sweep = c, r, a0, sweep

    def point(self, t, dr=0.0):
        a = math.radians(self.a0 + self.sweep * t)
        return (self.c[0] + (self.r + dr) * math.cos(a), self.c[1] + (self.r + dr) * math.sin(a))

    def points(self, dr=0.0, reverse=False):
        n = max(2, int(math.ceil(abs(self.sweep) / RB_ARC_STEP)))
        ts = [i / n for i in range(n + 1)]
        return [self.point(t, dr) for t in (reversed(ts) if reverse else ts)]

    def length(self):
        return abs(math.radians(self.sweep)) * self.r


def turn(p, heading, r, sweep):
    """The arc of radius r that starts at p with heading (deg) and turns by sweep (deg, > 0 left)."""
    side = 1.0 if sweep > 0 else -1.0
    h = math.radians(heading)
    c = (p[0] - side * r * math.sin(h), p[1] + side * r * math.cos(h))
    a0 = math.degrees(math.atan2(p[1] - c[1], p[0] - c[0]))
    return Arc(c, r, a0, sweep)


def rotate(p, deg):
    a = math.radians(deg)
    return (p[0] * math.cos(a) - p[1] * math.sin(a), p[0] * math.sin(a) + p[1] * math.cos(a))


def roundabout_geometry(g=RB):
    """One part of the block for the leg at 180 deg (traffic entering eastbound, heading 0), with
    the block centre at the origin: dict of arcs for the right lane (SUMO lane 0), the radius step
    to the left lane, and where the leg's straight ends. The other legs are this rotated by 90 deg
    steps (counterclockwise: 180 -> 270 -> 0 -> 90), as the block's four parts are."""
    w, n, ang, rx = g['width'], g['lanes'], g['angle'], g['exit_radius']
    r_merge = (2 * n - 1) * w + g['inner_radius']
    r_between = ((2 * n - 1) * w / 2 + rx) / math.cos(math.radians(ang)) - rx
    # Build from an arbitrary start (the entry straight's right-lane end at x=0), then shift so the
    # block centre -- the crossing of the leg axes -- is the origin.
    right = (n - 0.5) * w                      # right lane centre, metres right of the leg axis
    entry = turn((0.0, -right), 0.0, rx, -ang)
    m = entry.point(1)
    merge = turn(m, -ang, r_merge, 2 * ang - 90)
    d = merge.point(1)
    exit_ = turn(d, -ang + (2 * ang - 90), rx, -ang)     # heading at d: -20 deg
    between = turn(d, -ang + (2 * ang - 90), r_between, 180 - 2 * ang)
    # The exit straight runs south (heading -90) with its right lane 'right' m west of the axis of
    # the leg at 270 deg: that axis is x = x_c, and the block centre is (x_c, 0).
    x_c = exit_.point(1)[0] + right
    shift = lambda p: (p[0] - x_c, p[1])
    for a in (entry, merge, exit_, between):
        a.c = shift(a.c)
    return dict(entry=entry, merge=merge, exit=exit_, between=between, straight_end=-x_c,
                r_merge=r_merge, r_between=r_between)


def roundabout():
    g = RB
    geo = roundabout_geometry(g)
    w, L = g['width'], g['exit_length']
    x0 = geo['straight_end']            # the leg straights end here (negative: leg at 180 deg)
    legs = [('w', 0), ('s', 90), ('e', 180), ('n', 270)]   # rotation of the canonical part
    fmt = lambda pts: ' '.join(f'{x:.3f},{y:.3f}' for x, y in pts)
    # The lane 3.5 m left of an arc's right lane: radius + w on right turns, - w on left turns.
    left = lambda arc: w if arc.sweep < 0 else -w
    nodes, edges, cons = [], [], ['<!-- entry lane i -> ring lane i; ring lane i -> next ring lane i and exit lane i,'
                                  ' so every entry lane reaches every exit (U-turn = full lap); every internal lane'
                                  ' has the shape of its MetaDrive lane (tools/gen_scenarios.py) -->']
    ids = {}
    for i, (k, rot) in enumerate(legs):
        nxt = legs[(i + 1) % 4][0]
        ids[k] = f'ring_{k}{nxt}'
    prev = {legs[(i + 1) % 4][0]: legs[i] for i in range(4)}
    lane_pts = lambda arc, lane, rot, dr=0.0, reverse=False: [rotate(p, rot) for p in arc.points(
        (left(arc) if lane == 1 else 0.0) + dr, reverse)]
    for i, (k, rot) in enumerate(legs):
        K, J = k.upper(), f'r{k.upper()}'
        fx, fy = rotate((x0 - L, 0.0), rot)
        nodes.append(node(K, fx, fy, 'dead_end', ' fringe="outer"'))
        # Junction: the leg's exit bend (from the previous part), its entry bend, the ring between
        # them, and the island between the bends (MetaDrive draws no line there); bounded by the
        # bends' outer edges, the leg's end and the ring's inner edge.
        pk, prot = prev[k]
        ex, bw, en = geo['exit'], geo['between'], geo['entry']
        half = 0.5 * w
        poly = []
        poly += [rotate(p, prot) for p in bw.points(-w - half)]            # ring inner edge D -> M
        poly += [rotate(p, rot) for p in en.points(-half, reverse=True)]    # entry bend outer edge M -> leg
        poly += [rotate(p, prot) for p in ex.points(-half, reverse=True)]   # exit bend outer edge leg -> D
        jx, jy = rotate((x0 + 2.0, 0.0), rot)
        nodes.append(node(J, jx, jy, 'unregulated', f' shape="{fmt(poly)}"'))
        # Leg straights: axis from the fringe to the junction, lanes spread to the right.
        a, b = rotate((x0 - L, 0.0), rot), rotate((x0, 0.0), rot)
        edges.append(edge(f'in_{k}', K, J, 2, f' priority="1" shape="{fmt([a, b])}"'))
        edges.append(edge(f'out_{k}', J, K, 2, f' priority="1" shape="{fmt([b, a])}"'))
    for i, (k, rot) in enumerate(legs):
        nxt = legs[(i + 1) % 4][0]
        mg = geo['merge']
        centre = [rotate(p, rot) for p in mg.points(-0.5 * w)]  # between the two lanes
        lanes = ''.join(f'<lane index="{ln}" shape="{fmt(lane_pts(mg, ln, rot))}"/>' for ln in (0, 1))
        edges.append(f'<edge id="{ids[k]}" from="r{k.upper()}" to="r{nxt.upper()}" numLanes="2"{LANE} priority="2"'
                     f' spreadType="center" shape="{fmt(centre)}">{lanes}</edge>')
    for i, (k, rot) in enumerate(legs):
        pk, prot = prev[k]
        into, outof = ids[pk], ids[k]
        for ln in (0, 1):
            cons.append(f'<connection from="in_{k}" to="{outof}" fromLane="{ln}" toLane="{ln}"'
                        f' shape="{fmt(lane_pts(geo["entry"], ln, rot))}"/>')
            cons.append(f'<connection from="{into}" to="{outof}" fromLane="{ln}" toLane="{ln}"'
                        f' shape="{fmt(lane_pts(geo["between"], ln, prot))}"/>')
            cons.append(f'<connection from="{into}" to="out_{k}" fromLane="{ln}" toLane="{ln}"'
                        f' shape="{fmt(lane_pts(geo["exit"], ln, prot))}"/>')
    extra = [f'<roundabout nodes="{" ".join("r" + k.upper() for k, _ in legs)}" edges="{" ".join(ids[k] for k, _ in legs)}"/>']
    emit('roundabout', nodes, edges, cons, extra)


# ---------------------------------------------------------------- bottleneck
def bottleneck():
    """Straight road along x: 4+4 lanes (60 m), 20 m taper junction, 1+1 lane neck (20 m), 20 m taper
    junction, 4+4 lanes (60 m). The taper junctions carry explicit trapezoid shapes."""
    L4, T, N = 60.0, 20.0, 20.0
    xa = L4 + T / 2            # node in the middle of the west taper
    xb = L4 + T + N + T / 2    # node in the middle of the east taper
    xe = 2 * L4 + 2 * T + N
    W4, W1 = 4 * 3.5, 3.5       # half widths of the 4+4 and 1+1 cross sections

    def trapezoid(x_wide, x_narrow):
        pts = [(x_wide, -W4), (x_narrow, -W1), (x_narrow, W1), (x_wide, W4)]
        return ' '.join(f'{x:.2f},{y:.2f}' for x, y in pts)
    nodes = [node('W', 0, 0, 'dead_end', ' fringe="outer"'),
             node('A', xa, 0, 'unregulated', f' shape="{trapezoid(L4, L4 + T)}"'),
             node('B', xb, 0, 'unregulated', f' shape="{trapezoid(xe - L4, xe - L4 - T)}"'),
             node('E', xe, 0, 'dead_end', ' fringe="outer"')]
    edges = [edge('in_w', 'W', 'A', 4), edge('out_w', 'A', 'W', 4),
             edge('neck_e', 'A', 'B', 1), edge('neck_w', 'B', 'A', 1),
             edge('out_e', 'B', 'E', 4), edge('in_e', 'E', 'B', 4)]
    cons = ['<!-- all 4 lanes merge into the neck lane; the neck lane fans out to all 4 lanes; no U-turns -->']
    for lane in range(4):
        cons.append(con('in_w', 'neck_e', lane, 0))
        cons.append(con('in_e', 'neck_w', lane, 0))
    for lane in range(4):
        cons.append(con('neck_e', 'out_e', 0, lane))
        cons.append(con('neck_w', 'out_w', 0, lane))
    emit('bottleneck', nodes, edges, cons)


# ---------------------------------------------------------------- grid
GRID_LEG = 71.0  # fringe node distance from the boundary junction: 60 m lanes after trimming


def grid(F=None):
    """4x4 priority junctions J<col><row> at (100*col, 100*row), 2+2 lanes everywhere, one fringe leg
    (in_<side><k> / out_<side><k>) per boundary junction and side: 16 legs."""
    F = GRID_LEG if F is None else F
    n, B = 4, 100.0
    nodes, edges = [], []
    pos = {}
    for c in range(n):
        for r in range(n):
            pos[f'J{c}{r}'] = (c * B, r * B)
            nodes.append(node(f'J{c}{r}', c * B, r * B, 'unregulated'))
    links = []  # (edge id, from, to)
    for c in range(n):
        for r in range(n):
            for dc, dr in ((1, 0), (0, 1)):
                if c + dc < n and r + dr < n:
                    a, b = f'J{c}{r}', f'J{c + dc}{r + dr}'
                    links += [(f'{a}_{b}', a, b), (f'{b}_{a}', b, a)]
    fringe = []
    for k in range(n):
        fringe += [('n', k, f'J{k}{n - 1}', (k * B, (n - 1) * B + F)),
                   ('s', k, f'J{k}0', (k * B, -F)),
                   ('w', k, f'J0{k}', (-F, k * B)),
                   ('e', k, f'J{n - 1}{k}', ((n - 1) * B + F, k * B))]
    for side, k, j, (x, y) in fringe:
        fid = f'{side.upper()}{k}'
        pos[fid] = (x, y)
        nodes.append(node(fid, x, y, 'dead_end', ' fringe="outer"'))
        links += [(f'in_{side}{k}', fid, j), (f'out_{side}{k}', j, fid)]
    for eid, a, b in links:
        edges.append(edge(eid, a, b, 2))
    # explicit connections at every junction: lane 0 -> right (both lanes) and straight (both lanes);
    # lane 1 -> straight (lane 1), left (both lanes) and U-turn (lane 1). Lanes mix, so every lane
    # reaches every exit.
    cons = ['<!-- lane 0: right turn + straight (each to both lanes); lane 1: straight (lane 1),'
            ' left turn (to both lanes), U-turn (lane 1) -->']
    for j in sorted(k for k in pos if k.startswith('J')):
        inc = [(e, a) for e, a, b in links if b == j]
        out = [(e, b) for e, a, b in links if a == j]
        jx, jy = pos[j]
        for ein, a in inc:
            ax, ay = pos[a]
            hin = math.atan2(jy - ay, jx - ax)
            for eout, b in out:
                bx, by = pos[b]
                turn = math.degrees(math.atan2(by - jy, bx - jx) - hin)
                turn = (turn + 180) % 360 - 180  # left positive
                if abs(turn) < 1:
                    cons += [con(ein, eout, 0, 0), con(ein, eout, 0, 1), con(ein, eout, 1, 1)]
                elif abs(abs(turn) - 180) < 1:
                    cons.append(con(ein, eout, 1, 1))
                elif turn < 0:
                    cons += [con(ein, eout, 0, 0), con(ein, eout, 0, 1)]
                else:
                    cons += [con(ein, eout, 1, 0), con(ein, eout, 1, 1)]
    emit('grid', nodes, edges, cons)


SCENARIOS = {'intersection': intersection, 'roundabout': roundabout, 'bottleneck': bottleneck, 'grid': grid}

if __name__ == '__main__':
    for n in (sys.argv[1:] or SCENARIOS):
        SCENARIOS[n]()
