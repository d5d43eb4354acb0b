#!/usr/bin/env bash
# The HTML report as a reader opens it: `starling report` of the study's committed parts
# (results/study/study_intersection/part-*.sqlite, merged), loaded in Debian's headless Chromium at
# a laptop's width. A probe script, put in front of the page's own content in a copy, records every
# script error and console error, and after load checks that every figure drew (each inline SVG has
# a size and drawn paths, each <img> loaded) and that the page is no wider than the window (tables
# scroll inside their boxes, the page never sideways). The report opens with the headline, then the
# figures, with the per-run tables collapsed. Optionally writes a screenshot of the page's top.
#
# Usage: tests/tools/report_browser_test.sh STARLING_BINARY SOURCE_DIR [SCREENSHOT.png]
set -euo pipefail
[ $# -ge 2 ] && [ $# -le 3 ] || { echo "usage: $0 STARLING_BINARY SOURCE_DIR [SCREENSHOT.png]" >&2; exit 2; }
bin=$(realpath "$1") src=$2 shot=${3:-}
browser=$(command -v chromium || true)
[ -n "$browser" ] || { echo "report_browser_test: chromium is not installed (tools/install_deps.sh installs it)" >&2; exit 1; }
command -v gnuplot > /dev/null || { echo "report_browser_test: gnuplot is not installed (tools/install_deps.sh)" >&2; exit 1; }
parts=("$src"/results/study/study_intersection/part-*.sqlite)
[ -f "${parts[0]}" ] || { echo "report_browser_test: no committed study part under $src/results/study" >&2; exit 1; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" merge "$tmp/merged.sqlite" "${parts[@]}" > "$tmp/merge.log" 2>&1 || { cat "$tmp/merge.log"; exit 1; }
# Run from the folder, so the page names the store as a reader's own report would: merged.sqlite.
(cd "$tmp" && "$bin" report --db merged.sqlite --out report) > "$tmp/report.log" 2>&1 || { cat "$tmp/report.log"; exit 1; }
page=$tmp/report/report.html

# The order a reader meets: headline, forest plots, curves, exposure, then the collapsed details.
order_of() { grep -n -m1 -F "$1" "$page" | cut -d: -f1; }
headline=$(order_of "<h2>The study's question") forest=$(order_of "<h2>Paired differences")
curves=$(order_of "<h2>Learning curves") exposure=$(order_of "(exposure_cells.csv)</h2>") details=$(order_of "<h2>Details")
for v in headline forest curves exposure details; do
  [ -n "${!v}" ] || { echo "report_browser_test: the page has no $v section" >&2; exit 1; }
done
[ "$headline" -lt "$forest" ] && [ "$forest" -lt "$curves" ] && [ "$curves" -lt "$exposure" ] && [ "$exposure" -lt "$details" ] ||
  { echo "report_browser_test: sections out of order (lines: headline $headline, forest $forest, curves $curves, exposure $exposure, details $details)" >&2; exit 1; }
grep -q '<details><summary>Train runs' "$page" || { echo "report_browser_test: the per-run tables are not collapsed" >&2; exit 1; }

# The probe: errors from the first byte on, then the checks once everything has loaded. Its verdict
# goes into the DOM, which --dump-dom prints.
probe='<script>
window.__errors = [];
window.addEventListener("error", e => window.__errors.push("error: " + (e.message || (e.target && e.target.outerHTML) || "?")), true);
for (const k of ["error", "warn"]) { const f = console[k]; console[k] = (...a) => { window.__errors.push("console." + k + ": " + a.join(" ")); f.apply(console, a); }; }
window.addEventListener("load", () => {
  const out = [];
  const svgs = [...document.querySelectorAll("svg")];
  if (svgs.length === 0) out.push("no figure on the page");
  svgs.forEach((s, i) => {
    const r = s.getBoundingClientRect();
    if (r.width < 100 || r.height < 100) out.push("figure " + i + " is " + r.width + "x" + r.height + " px");
    if (s.querySelectorAll("path, polyline, polygon, line").length < 5) out.push("figure " + i + " drew nothing");
  });
  document.querySelectorAll("img").forEach(im => { if (!im.complete || im.naturalWidth === 0) out.push("image " + im.src + " did not load"); });
  const w = document.documentElement.scrollWidth, v = window.innerWidth;
  if (w > v) out.push("the page is " + w + " px wide in a " + v + " px window");
  out.push(...window.__errors);
  const p = document.createElement("pre");
  p.id = "probe-result";
  p.textContent = "PROBE " + svgs.length + " figures; " + (out.length ? "FAIL " + out.join(" | ") : "OK");
  document.body.appendChild(p);
});
</script>'
{ printf '%s\n' "$probe"; cat "$page"; } > "$tmp/report/probed.html"
flags=(--headless --no-sandbox --disable-gpu --no-first-run --disable-extensions --window-size=1280,900
       --user-data-dir="$tmp/profile" --virtual-time-budget=10000)
"$browser" "${flags[@]}" --enable-logging=stderr --v=0 --dump-dom "file://$tmp/report/probed.html" \
  > "$tmp/dom.html" 2> "$tmp/browser.log" || { echo "report_browser_test: chromium failed:" >&2; tail -n 20 "$tmp/browser.log" >&2; exit 1; }
result=$(grep -o 'PROBE [0-9][^<]*' "$tmp/dom.html" | tail -n 1 || true)
[ -n "$result" ] || { echo "report_browser_test: the probe never reported (page did not load?)" >&2; tail -n 20 "$tmp/browser.log" >&2; exit 1; }
echo "report_browser_test: $result"
# Console errors Chromium logged itself (a resource the page asked for and did not get, say).
if grep -E 'CONSOLE\(|Failed to load resource' "$tmp/browser.log" | grep -v 'PROBE' > "$tmp/console.txt"; then
  echo "report_browser_test: the browser logged console messages:" >&2
  cat "$tmp/console.txt" >&2
  exit 1
fi
case $result in *" OK") ;; *) exit 1 ;; esac

if [ -n "$shot" ]; then
  # The top of the page with the first forest plot: a taller window than the probe's.
  "$browser" "${flags[@]/--window-size=1280,900/--window-size=1280,1500}" --hide-scrollbars --screenshot="$shot" "file://$page" > /dev/null 2>&1
  [ -s "$shot" ] || { echo "report_browser_test: no screenshot written to $shot" >&2; exit 1; }
  echo "report_browser_test: screenshot $shot"
fi
