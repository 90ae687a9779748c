#!/usr/bin/env bash
# The ankle-workspace finding says "reproduced" for a table only when its numbers are within the
# stated tolerance: the committed fixture (Table 1 within 1.45 mm), then the same fixture with
# Table 1's x minimum moved 3 mm and Table 2's roll maximum 0.02°, which must read NOT reproduced.
set -euo pipefail
arcid="$1"
fixture="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
render() {  # render IN_DIR -> the report's Markdown on stdout
  "$arcid" report --in "$1" --out "$1/report" >/dev/null
  cat "$1/report/report.md"
}
mkdir -p "$work/good" "$work/bad"
cp -r "$fixture" "$work/good/ankle-workspace"
cp -r "$fixture" "$work/bad/ankle-workspace"
good="$(render "$work/good")"
for t in table1 table2 axis_angles; do
  grep -q "$t: reproduced" <<<"$good" || { echo "fixture: $t not reported reproduced"; exit 1; }
done
grep -q "NOT reproduced" <<<"$good" && { echo "fixture: a table reported NOT reproduced"; exit 1; }
awk -F, 'BEGIN { OFS = "," }
  $1 == "table1" && $2 == "x" { $4 = $4 - 3 }
  $1 == "table2" && $2 == "roll" { $5 = $5 + 0.02 }
  { print }' "$fixture/workspace.csv" >"$work/bad/ankle-workspace/workspace.csv"
bad="$(render "$work/bad")"
for t in table1 table2; do
  grep -q "$t: NOT reproduced" <<<"$bad" || { echo "perturbed $t still reported reproduced"; exit 1; }
done
grep -q "axis_angles: reproduced" <<<"$bad" || { echo "axis angles lost"; exit 1; }
echo "ankle finding: ok"
