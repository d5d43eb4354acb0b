#!/usr/bin/env bash
# Rebuilds one scenario's net into a temporary directory and compares it with the committed
# <name>.net.xml. Only XML comments (the header netconvert stamps with date/time and the
# options) are ignored. Exit 0 when identical, 1 on mismatch, 2 on usage/build errors.
# Usage: tools/check_net_rebuild.sh sumo_scenarios/<name>
set -uo pipefail
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
if [ $# -ne 1 ]; then
  echo "usage: $0 SCENARIO_DIR" >&2
  exit 2
fi
d="${1%/}"
name="$(basename "$d")"
cfg="$d/$name.netccfg"
net="$d/$name.net.xml"
for f in "$cfg" "$net"; do
  if [ ! -f "$f" ]; then
    echo "check_net_rebuild: scenario '$name': missing $f" >&2
    exit 2
  fi
done
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
if ! netconvert -c "$cfg" --output-file "$tmp/$name.net.xml" >"$tmp/netconvert.log" 2>&1; then
  echo "check_net_rebuild: scenario '$name': netconvert failed:" >&2
  cat "$tmp/netconvert.log" >&2
  exit 2
fi
# keep the comments' newlines so that line numbers match the original files
strip() { perl -0777 -pe 's/<!--(.*?)-->/"\n" x ($1 =~ tr{\n}{})/gse' "$1"; }
strip "$net" >"$tmp/committed.xml"
strip "$tmp/$name.net.xml" >"$tmp/rebuilt.xml"
if ! cmp -s "$tmp/committed.xml" "$tmp/rebuilt.xml"; then
  first="$(diff "$tmp/committed.xml" "$tmp/rebuilt.xml" | head -n 4)"
  line="$(cmp "$tmp/committed.xml" "$tmp/rebuilt.xml" | sed -n 's/.* line \([0-9]*\).*/\1/p')"
  echo "check_net_rebuild: scenario '$name': committed $net differs from a fresh netconvert build" >&2
  echo "  first differing line: $line" >&2
  echo "  committed: $(sed -n "${line}p" "$tmp/committed.xml")" >&2
  echo "  rebuilt:   $(sed -n "${line}p" "$tmp/rebuilt.xml")" >&2
  echo "  rebuild with tools/build_nets.sh $d and commit the result" >&2
  exit 1
fi
echo "check_net_rebuild: scenario '$name': OK"
