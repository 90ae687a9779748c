#!/usr/bin/env bash
# Renders the report from experiment outputs and checks that its files exist and are complete:
#   check_report.sh ARCID FIXTURE_DIR   (report only, from the committed fixture)
#   check_report.sh ARCID --reproduce   (arcid reproduce --quick first: the CI smoke test)
set -euo pipefail
arcid="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
if [ "$2" = "--reproduce" ]; then
  in="$work/out"
  "$arcid" reproduce --quick --threads 2 --out "$in" >/dev/null 2>"$work/log" || { cat "$work/log"; exit 1; }
  report="$in/report"
else
  in="$2"
  report="$work/report"
  "$arcid" report --in "$in" --out "$report" >/dev/null
fi
html="$report/index.html"
md="$report/report.md"
[ -s "$html" ] && [ -s "$md" ] || { echo "report files missing"; exit 1; }
grep -q '^<!DOCTYPE html>' "$html" && grep -q '</html>' "$html" || { echo "HTML incomplete"; exit 1; }
# Every experiment folder has its section, and sections contain tables.
for manifest in "$in"/*/manifest.json; do
  name="$(basename "$(dirname "$manifest")")"
  grep -q "($name)" "$md" || { echo "no section for $name"; exit 1; }
done
[ "$(grep -c '<table>' "$html")" -ge 4 ] || { echo "too few tables"; exit 1; }
# After a run, the sections follow the experiment registry's order (`arcid run --list`), which
# each manifest records; the report keeps no order of its own.
if [ "$2" = "--reproduce" ]; then
  listed="$("$arcid" run --list | awk '{print $1}')"
  shown="$(sed -n 's/^## .*(\([a-z0-9-]*\))$/\1/p' "$md")"
  [ "$listed" = "$shown" ] || { printf 'sections not in the run order:\n%s\n' "$shown"; exit 1; }
fi
# Every method a finding ranks carries its failure rate, and no section names tracker items.
if grep -E '^- .*(closest to|ahead of|Largest difference)' "$md" | grep -v 'failed)' | grep -q .; then
  echo "a finding ranks methods without their failure rates"; exit 1
fi
if grep -Eiq '\bissue [0-9]+' "$md"; then echo "the report names a tracker item"; exit 1; fi
# Every section opens with its summary (a quoted block right after the heading).
if awk '/^## /{h=1; next} h && NF {if ($0 !~ /^>/) bad=1; h=0} END {exit !bad}' "$md"; then
  echo "a section does not open with its summary"; exit 1
fi
# Every figure the report references exists (gnuplot is a dependency, so there must be some).
figures=$(grep -o 'figures/[a-z0-9_]*\.svg' "$html" | sort -u)
[ -n "$figures" ] || { echo "no figures"; exit 1; }
for f in $figures; do
  [ -s "$report/$f" ] && [ -s "$report/${f%.svg}.png" ] || { echo "missing $f"; exit 1; }
  grep -q '</svg>' "$report/$f" || { echo "$f is not a complete SVG"; exit 1; }
done
echo "report: complete ($(echo "$figures" | wc -l) figures)"
