#!/usr/bin/env bash
# Learning unchanged under bf16 and --overlap (issue 10): benign ippo on the intersection in each
# configuration directory DIR/CFG (as tools/learning_evidence.sh wrote them), seeds SEEDS. Prints, per
# tenth of training (mean over the iterations of that tenth), each run's success and crash, each
# configuration's seed range and mean, and whether every configuration's mean lies inside the
# reference configuration's seed range (the first CFG) and the ranges overlap.
# Usage: tools/precision_table.sh [DIR=results/precision] [CFG...=fp32 bf16 bf16-overlap]
#   SEEDS="1 2 3" (default), ALGO=ippo (default; the runs' algorithm, as their files name it, e.g. copo
#   for a before/after check of CoPO's update); the runs, for each CFG and its flags:
#   ENV_STEPS=100000 RUNS="intersection:ippo:1 intersection:ippo:2 intersection:ippo:3" \
#     EXTRA="--precision bf16 --overlap true" tools/learning_evidence.sh DIR/bf16-overlap
set -euo pipefail
dir=${1:-results/precision}
shift || true
cfgs=("$@")
[ ${#cfgs[@]} -gt 0 ] || cfgs=(fp32 bf16 bf16-overlap)
seeds=${SEEDS:-"1 2 3"}
algo=${ALGO:-ippo}
[[ $algo =~ ^[a-z0-9-]+$ ]] || { echo "precision_table: ALGO '$algo' must be an algorithm name, e.g. ippo or copo" >&2; exit 2; }
py=/usr/bin/python3
[ -x "$py" ] || py=python3
"$py" - "$dir" "$seeds" "$algo" "${cfgs[@]}" <<'PY'
import os, sqlite3, sys
d, seeds, algo, cfgs = sys.argv[1], [int(s) for s in sys.argv[2].split()], sys.argv[3], sys.argv[4:]
runs = {}
for c in cfgs:
    for s in seeds:
        path = os.path.join(d, c, f"intersection_{algo}_s{s}.sqlite")
        if not os.path.isfile(path):
            sys.exit(f"precision_table: no {path} (run tools/learning_evidence.sh for {c}, seed {s})")
        db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
        rows = db.execute("""SELECT (iteration - 1) * 10 / (SELECT MAX(iteration) FROM iterations) AS tenth,
                                    AVG(success_rate), AVG(crash_rate), MAX(env_steps)
                             FROM iterations GROUP BY tenth ORDER BY tenth""").fetchall()
        info = db.execute("""SELECT status, precision, git_commit, config_ini LIKE '%overlap = true%',
                                    (SELECT MAX(env_steps) FROM iterations), (SELECT COUNT(*) FROM iterations),
                                    (SELECT SUM(sim_s) FROM iterations), (SELECT SUM(inference_s) FROM iterations),
                                    (SELECT SUM(update_s) FROM iterations)
                             FROM runs""").fetchone()
        runs[(c, s)] = ({t: (su, cr, es) for t, su, cr, es in rows}, info)
        db.close()
ref = cfgs[0]
for k, name in ((0, "success"), (1, "crash")):
    print(f"== {name} by tenth of training (mean over its iterations); range = [min, max] over seeds {seeds}")
    head = ["tenth", "env_steps"] + [f"{c}_s{s}" for c in cfgs for s in seeds] + \
           [f"{c} mean [range]" for c in cfgs] + ["means in ref range", "ranges overlap"]
    print("  ".join(head))
    inside_all = overlap_all = 0
    for t in range(10):
        vals = {c: [runs[(c, s)][0][t][k] for s in seeds] for c in cfgs}
        env_steps = max(runs[(c, s)][0][t][2] for c in cfgs for s in seeds)
        lo = {c: min(v) for c, v in vals.items()}
        hi = {c: max(v) for c, v in vals.items()}
        mean = {c: sum(v) / len(v) for c, v in vals.items()}
        inside = all(lo[ref] - 5e-4 <= mean[c] <= hi[ref] + 5e-4 for c in cfgs)
        overlap = all(hi[a] + 5e-4 >= lo[b] for a in cfgs for b in cfgs)
        inside_all += inside
        overlap_all += overlap
        cells = [str(t + 1), str(env_steps)] + [f"{v:.3f}" for c in cfgs for v in vals[c]] + \
                [f"{mean[c]:.3f} [{lo[c]:.3f}, {hi[c]:.3f}]" for c in cfgs] + \
                ["yes" if inside else "no", "yes" if overlap else "no"]
        print("  ".join(cells))
    print(f"   tenths with every mean inside {ref}'s seed range: {inside_all}/10; with all ranges overlapping: {overlap_all}/10")
print("== runs")
for c in cfgs:
    for s in seeds:
        st, prec, commit, overlap, es, its, sim, inf, upd = runs[(c, s)][1]
        print(f"{c} seed {s}: {st}, {prec}{', overlap' if overlap else ''}, commit {commit}, {es} env steps, "
              f"{its} iterations; sim {sim:.0f} s, inference {inf:.0f} s, update {upd:.0f} s")
PY
