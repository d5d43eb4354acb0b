#!/usr/bin/python3
"""Precision at the study's budget (issue 19 item 3): two modes' train runs of the same seeds, compared
by tenth of training. For each tenth, each mode's range over its seeds (min..max of the tenth's mean
success) and whether the two ranges overlap; the final success (mean over seeds of the last tenth)
of each mode and their difference; and the rule's verdict: the study runs in the fast mode when the
ranges overlap in most tenths (6 or more of 10) and the final success differs by less than .05,
otherwise in the reference mode.

Usage: tools/precision_1m.py --reference fp32_s31.sqlite fp32_s32.sqlite --fast bf16_s31.sqlite bf16_s32.sqlite
       [--fast-tenths "s31: .20 .56 ...; s32: ..."]   (tenths of runs whose stores are gone, as committed)
Each store's first train run is read (read-only)."""
import argparse
import sqlite3
import sys


def tenths(path):
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    run, = db.execute("SELECT MIN(run_id) FROM runs WHERE command = 'train'").fetchone()
    if run is None:
        sys.exit(f"precision_1m: {path} holds no train run")
    n, = db.execute("SELECT MAX(iteration) FROM iterations WHERE run_id = ?", (run,)).fetchone()
    rows = db.execute("SELECT (iteration - 1) * 10 / ?, AVG(success_rate) FROM iterations WHERE run_id = ?"
                      " GROUP BY (iteration - 1) * 10 / ? ORDER BY 1", (n, run, n)).fetchall()
    seed, precision, commit = db.execute("SELECT seed, precision, git_commit FROM runs WHERE run_id = ?", (run,)).fetchone()
    return [v for _, v in rows], f"seed {seed}, {precision.split(' ')[0]}, commit {commit}, {n} iterations"


def parse_given(text):
    out = []
    for part in text.split(";"):
        label, values = part.split(":")
        out.append(([float(v) for v in values.split()], label.strip() + " (as committed)"))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--reference", nargs="+", required=True, help="stores of the reference mode (fp32 synchronous)")
    ap.add_argument("--fast", nargs="*", default=[], help="stores of the fast mode (bf16 --overlap)")
    ap.add_argument("--fast-tenths", default="", help="the fast mode's tenths as text, for runs whose stores are gone")
    a = ap.parse_args()
    ref = [tenths(p) for p in a.reference]
    fast = [tenths(p) for p in a.fast] + (parse_given(a.fast_tenths) if a.fast_tenths else [])
    if len(ref) < 2 or len(fast) < 2:
        sys.exit("precision_1m: give at least two runs of each mode")
    for name, runs in (("reference", ref), ("fast", fast)):
        for t, label in runs:
            print(f"{name:9s} {label}: " + " ".join(f"{v:.3f}" for v in t))
    overlaps = 0
    print("tenth  reference range  fast range     overlap")
    for k in range(10):
        r = [t[k] for t, _ in ref]
        f = [t[k] for t, _ in fast]
        ok = max(min(r), min(f)) <= min(max(r), max(f))
        overlaps += ok
        print(f"{k + 1:5d}  {min(r):.3f}..{max(r):.3f}     {min(f):.3f}..{max(f):.3f}    {'yes' if ok else 'no'}")
    final_r = sum(t[9] for t, _ in ref) / len(ref)
    final_f = sum(t[9] for t, _ in fast) / len(fast)
    diff = final_f - final_r
    print(f"ranges overlap in {overlaps} of 10 tenths; final success (last tenth, mean over seeds): "
          f"reference {final_r:.3f}, fast {final_f:.3f}, difference {diff:+.3f}")
    fast_ok = overlaps >= 6 and abs(diff) < 0.05
    print("verdict: " + ("the fast mode (bf16 --overlap) for the study" if fast_ok else
                         "the reference mode (fp32 synchronous) for the study"))


if __name__ == "__main__":
    main()
