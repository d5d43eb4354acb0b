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
    nodes = [node('C', 0, 0, 'priority', ' radius="10"')]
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
def arc(r, a0, a1, step=7.5):
    """Points of a counterclockwise arc of radius r from angle a0 to a1 (degrees)."""
    n = max(2, int(round((a1 - a0) / step)))
    pts = []
    for i in range(n + 1):
        a = math.radians(a0 + (a1 - a0) * i / n)
        pts.append(f'{r * math.cos(a):.2f},{r * math.sin(a):.2f}')
    return ' '.join(pts)


def roundabout(D=None):
    R = 30.0   # ring edge line = inner ring border; 2 lanes spread outwards: centres at 31.75 and 35.25 m
    if D is None:
        D = RB_LEG
    ring = [('e', 0), ('n', 90), ('w', 180), ('s', 270)]
    nodes, edges, cons = [], [], ['<!-- entry lane i -> ring lane i; ring lane i -> next ring lane i and exit lane i,'
                                  ' so every entry lane reaches every exit (U-turn = full lap) -->']
    for k, a in ring:
        x, y = R * math.cos(math.radians(a)), R * math.sin(math.radians(a))
        nodes.append(node(f'r{k.upper()}', x, y, 'priority'))
        fx, fy = D * math.cos(math.radians(a)), D * math.sin(math.radians(a))
        nodes.append(node(k.upper(), fx, fy, 'dead_end', ' fringe="outer"'))
        edges.append(edge(f'in_{k}', k.upper(), f'r{k.upper()}', 2, ' priority="1"'))
        edges.append(edge(f'out_{k}', f'r{k.upper()}', k.upper(), 2, ' priority="1"'))
    ids = []
    for i, (k, a) in enumerate(ring):
        k2, a2 = ring[(i + 1) % 4]
        a2 = a + 90
        eid = f'ring_{k}{k2}'
        ids.append(eid)
        edges.append(edge(eid, f'r{k.upper()}', f'r{k2.upper()}', 2, f' priority="2" shape="{arc(R, a, a2)}"'))
    for i, (k, a) in enumerate(ring):
        into, outof = ids[i - 1], ids[i]
        for lane in (0, 1):
            cons.append(con(f'in_{k}', outof, lane, lane))
            cons.append(con(into, outof, lane, lane))
            cons.append(con(into, f'out_{k}', lane, lane))
    extra = [f'<roundabout nodes="{" ".join("r" + k.upper() for k, _ in ring)}" edges="{" ".join(ids)}"/>']
    emit('roundabout', nodes, edges, cons, extra)


RB_LEG = 100.0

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
             node('A', xa, 0, 'priority', f' shape="{trapezoid(L4, L4 + T)}"'),
             node('B', xb, 0, 'priority', f' shape="{trapezoid(xe - L4, xe - L4 - T)}"'),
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
            nodes.append(node(f'J{c}{r}', c * B, r * B, 'priority'))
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
