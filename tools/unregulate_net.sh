#!/usr/bin/env bash
# Rewrites a SUMO net so that every junction is unregulated: no right-of-way rules, no traffic
# lights. SUMO 1.15 (Debian 12) aborts with
#   MSVehicle::getBackPositionOnLane(...): Assertion `false' failed.
# in the foe checks of priority / traffic_light / right_before_left / allway_stop ... junctions
# when the testbed's cars (placed by moveToXY) meet there; unregulated junctions have no foe
# checks, and the testbed decides collisions itself. netedit's and netconvert's defaults are
# priority junctions, so nets drawn there need this before `starling scenario check` accepts them.
#
# Usage: tools/unregulate_net.sh IN.net.xml OUT.net.xml   (OUT may equal IN)
# It exports IN as plain XML (netconvert --plain-output-prefix), sets type="unregulated" on every
# node that is not a dead end, drops traffic-light programs and link indices, and rebuilds with
# the same fixed options as the built-in scenarios (tools/build_nets.sh / sumo_scenarios/README.md).
# If you have the plain-XML sources, the same fix there is: type="unregulated" on the nodes (or
# netconvert --default.junctions.type unregulated for nodes without a type) and --tls.guess false.
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: $0 IN.net.xml OUT.net.xml" >&2
  exit 2
fi
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
in="$(realpath "$1")"
out="$(realpath -m "$2")"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
netconvert -s "$in" --plain-output-prefix "$tmp/p" --offset.disable-normalization true >/dev/null
# Nodes: every type but dead_end becomes unregulated; traffic-light attributes go.
sed -E -i '/<node /{ /type="dead_end"/! s/ type="[^"]*"/ type="unregulated"/; s/ tl(Type|Layout)?="[^"]*"//g; }' "$tmp/p.nod.xml"
# Connections: no traffic-light references.
sed -E -i 's/ tl="[^"]*"//g; s/ linkIndex2?="[^"]*"//g' "$tmp/p.con.xml"
types=()
[ -f "$tmp/p.typ.xml" ] && types=(--type-files "$tmp/p.typ.xml")
netconvert --node-files "$tmp/p.nod.xml" --edge-files "$tmp/p.edg.xml" --connection-files "$tmp/p.con.xml" "${types[@]}" \
  --output-file "$tmp/out.net.xml" --offset.disable-normalization true --no-turnarounds true \
  --junctions.corner-detail 5 --roundabouts.guess true --tls.guess false --tls.discard-loaded true >/dev/null
if grep -qE '<junction id="[^:"][^"]*" type="(priority|traffic_light|right_before_left|left_before_right|allway_stop|priority_stop|zipper|traffic_light_right_on_red|traffic_light_unregulated)"' "$tmp/out.net.xml"; then
  echo "unregulate_net: $out still has regulated junctions" >&2
  exit 1
fi
mv "$tmp/out.net.xml" "$out"
echo "unregulate_net: wrote $out (every junction unregulated)"
