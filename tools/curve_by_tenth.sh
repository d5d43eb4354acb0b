#!/usr/bin/env bash
# A train run's curve by tenth of training, from its run store: success, crash / out / timeout,
# entropy, approx_kl and the KL penalty's weight per tenth of its iterations, the last 5% of
# training (the report's window), and how its last tenth compares with its best.
#   tools/curve_by_tenth.sh STORE [RUN_ID]   (default: the store's first train run)
set -euo pipefail
db=${1:?usage: tools/curve_by_tenth.sh STORE [RUN_ID]}
[ -f "$db" ] || { echo "curve_by_tenth: no store '$db'" >&2; exit 2; }
q() { sqlite3 "file:$db?mode=ro" "$1"; }
run=${2:-$(q "SELECT MIN(run_id) FROM runs WHERE command = 'train'")}
n=$(q "SELECT MAX(iteration) FROM iterations WHERE run_id = $run")
[ -n "$n" ] || { echo "curve_by_tenth: run $run has no iterations" >&2; exit 2; }
tenth() { q "SELECT group_concat(v, ' ') FROM (SELECT $1 AS v FROM iterations WHERE run_id = $run GROUP BY (iteration - 1) * 10 / $n ORDER BY (iteration - 1) * 10 / $n)"; }
echo "run $run of $(basename "$db"): $(q "SELECT algorithm || ', ' || scenario || ', seed ' || seed || ', ' || precision || ', commit ' || git_commit FROM runs WHERE run_id = $run"), $n iterations"
echo "  success by tenth:        $(tenth "printf('%.3f', AVG(success_rate))")"
echo "  crash/out/timeout:       $(tenth "printf('%.2f/%.2f/%.2f', AVG(crash_rate), AVG(out_rate), AVG(timeout_rate))")"
echo "  entropy:                 $(tenth "printf('%.2f', AVG(entropy))")"
echo "  approx_kl:               $(tenth "printf('%.4f', AVG(approx_kl))")"
if [ "$(q "SELECT COUNT(*) FROM pragma_table_info('iterations') WHERE name = 'kl_coeff'")" = 1 ]; then
  echo "  kl_coeff:                $(tenth "printf('%.3g', AVG(kl_coeff))")"
fi
w=$(( (n + 19) / 20 ))
echo "  last 5% (iterations > $((n - w))): success/crash/out/timeout $(q "SELECT printf('%.3f / %.3f / %.3f / %.3f', AVG(success_rate), AVG(crash_rate), AVG(out_rate), AVG(timeout_rate)) FROM iterations WHERE run_id = $run AND iteration > $n - $w")"
echo "  last tenth / best tenth: $(q "WITH t AS (SELECT (iteration - 1) * 10 / $n AS k, AVG(success_rate) AS s FROM iterations WHERE run_id = $run GROUP BY k) SELECT printf('%.3f / %.3f = %.2f', (SELECT s FROM t WHERE k = 9), MAX(s), (SELECT s FROM t WHERE k = 9) / MAX(s)) FROM t")"
