#!/usr/bin/env bash
# Learning unchanged under bf16 (issue 10): benign ippo on the intersection, seeds 1 and 2, in fp32
# and in bf16, as tools/learning_evidence.sh wrote them (DIR/fp32 and DIR/bf16). Prints success and
# crash by tenth of training (mean over the iterations of that tenth) for the four runs, each
# precision's seed range, and whether the two ranges overlap in that tenth.
# Usage: tools/precision_table.sh [DIR=results/precision]
#   (the runs: for p in fp32 bf16; do ENV_STEPS=100000 RUNS="intersection:ippo:1 intersection:ippo:2" \
#    EXTRA="--precision $p" tools/learning_evidence.sh DIR/$p; done)
set -euo pipefail
dir=${1:-results/precision}
for p in fp32 bf16; do
  for s in 1 2; do
    [ -f "$dir/$p/intersection_ippo_s$s.sqlite" ] || { echo "no $dir/$p/intersection_ippo_s$s.sqlite"; exit 1; }
  done
done
tenths() {  # alias db
  echo "SELECT '$1' AS run, (iteration - 1) * 10 / (SELECT MAX(iteration) FROM $1.iterations) AS tenth,
        AVG(success_rate) AS success, AVG(crash_rate) AS crash, MAX(env_steps) AS env_steps
        FROM $1.iterations GROUP BY tenth"
}
for metric in success crash; do
  echo "== $metric by tenth of training (fp32 s1, s2 | bf16 s1, s2 | ranges overlap)"
  sqlite3 -header -column ":memory:" "
    ATTACH '$dir/fp32/intersection_ippo_s1.sqlite' AS f1; ATTACH '$dir/fp32/intersection_ippo_s2.sqlite' AS f2;
    ATTACH '$dir/bf16/intersection_ippo_s1.sqlite' AS b1; ATTACH '$dir/bf16/intersection_ippo_s2.sqlite' AS b2;
    WITH t AS ($(tenths f1) UNION ALL $(tenths f2) UNION ALL $(tenths b1) UNION ALL $(tenths b2)),
    w AS (SELECT tenth, MAX(env_steps) AS env_steps,
                 MAX(CASE run WHEN 'f1' THEN $metric END) AS fp32_s1, MAX(CASE run WHEN 'f2' THEN $metric END) AS fp32_s2,
                 MAX(CASE run WHEN 'b1' THEN $metric END) AS bf16_s1, MAX(CASE run WHEN 'b2' THEN $metric END) AS bf16_s2
          FROM t GROUP BY tenth)
    SELECT tenth + 1 AS tenth, env_steps, ROUND(fp32_s1, 3) AS fp32_s1, ROUND(fp32_s2, 3) AS fp32_s2,
           ROUND(bf16_s1, 3) AS bf16_s1, ROUND(bf16_s2, 3) AS bf16_s2,
           CASE WHEN MAX(fp32_s1, fp32_s2) + 5e-4 >= MIN(bf16_s1, bf16_s2)
                 AND MAX(bf16_s1, bf16_s2) + 5e-4 >= MIN(fp32_s1, fp32_s2) THEN 'yes' ELSE 'no' END AS overlap
    FROM w ORDER BY tenth;"
done
echo "== runs"
for p in fp32 bf16; do
  for s in 1 2; do
    sqlite3 "$dir/$p/intersection_ippo_s$s.sqlite" \
      "SELECT '$p seed $s: ' || status || ', ' || precision || ', commit ' || git_commit || ', ' || MAX(i.env_steps) || ' env steps, '
              || COUNT(*) || ' iterations'
       FROM runs r JOIN iterations i USING (run_id)"
  done
done
