#!/usr/bin/env bash
# Byte for byte, what two eomgen programs write: for a refactoring, the program
# before it (OLD) and after it (NEW) must agree on every output of every model.
#
#   scripts/compare_outputs.sh OLD_EOMGEN NEW_EOMGEN [MODEL...]
#
# Without MODELs: the shipped models, the datasheets, the determinism and textbook
# models and the coupled hand. For each model: the summary, --cpp, --json, --latex,
# --c, --python, --html and --matlab with --regressor --adaptive, and --stats without
# its times; the documents without the regressor by both methods for small models;
# then derive with other options (methods, linearization, baking, namespaces, URDF
# locks, errors), simulate runs (CSV and report without the wall time; of a plot,
# that it is a PNG) and identify runs (on data simulated by NEW: the summary, the
# JSON, weights, estimated accelerations, data that excite nothing, a bad file).
# --pdf is compared as well (its dates are fixed: the same bytes every run).
# Prints "same" or "DIFF" per case (with the files that differ); exit status 1 on any DIFF.
set -uo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 OLD_EOMGEN NEW_EOMGEN [MODEL...]" >&2
  exit 2
fi
old=$(realpath "$1")
new=$(realpath "$2")
shift 2
src=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
[ -n "${EOMGEN_KEEP_COMPARE:-}" ] || trap 'rm -rf "$work"' EXIT
models=("$@")
if [ ${#models[@]} -eq 0 ]; then
  for m in "$src"/models/*.yaml "$src"/models/*.urdf "$src"/tests/datasheet/*.yaml "$src"/tests/determinism/*.yaml \
           "$src"/tests/textbook/*.yaml "$src"/tests/coupling/*.yaml; do
    [[ $m == *.expected.yaml ]] || models+=("$m")
  done
fi
failed=0

# same LABEL: compares work/old/LABEL with work/new/LABEL.
same() {
  if diff -r -q "$work/old/$1" "$work/new/$1" >/dev/null; then
    echo "same $1"
  else
    echo "DIFF $1"
    diff -r -q "$work/old/$1" "$work/new/$1" | head -5
    failed=1
  fi
}

# run LABEL COMMAND ARGS...: eomgen COMMAND in a fresh directory per program; stdout,
# stderr (times and wall seconds masked) and the exit status kept with the files.
run() {
  local label=$1
  shift
  for side in old new; do
    local d="$work/$side/$label"
    mkdir -p "$d"
    (cd "$d" && "${!side}" "$@" >stdout.txt 2>stderr.txt; echo "exit $?" >>stdout.txt)
    sed -i -E 's/[0-9.e+-]+ ms/T ms/g; s/(evaluations|parameters|adaptive\)), [0-9.e+-]+ s/\1, T s/g; s/[0-9.]+ s$/T s/' \
      "$d/stdout.txt" "$d/stderr.txt"
    for png in "$d"/*.png; do [ -e "$png" ] && echo "png $(head -c 8 "$png" | od -An -tx1)" >>"$d/stdout.txt"; done
    rm -f "$d"/*.png
  done
  same "$label"
}

for m in "${models[@]}"; do
  label=$(basename "$m")
  run "$label" derive "$m" --regressor --adaptive --cpp m.hpp --json m.json --latex m.tex --c m.h --python m.py \
    --html m.html --matlab mdyn.m
  run "$label-stats" derive "$m" --stats -q
done
m=$src/models
# The documents without the regressor (whose sections would hide theirs), by both
# methods, for models small enough to show every step.
for small in two_link_planar cart_spring_pendulum three_link_planar scara cart_pole; do
  for method in lagrange newton-euler; do
    run "documents-$small-$method" derive "$m/$small.yaml" --method "$method" -q --latex d.tex --html d.html
  done
done
run both derive "$m/two_link_general.yaml" --method both
run newton-euler derive "$m/scara.yaml" --method newton-euler --json ne.json --cpp ne.hpp
run linearize derive "$m/cart_pole.yaml" --linearize --at "x=0,theta=pi" --json lin.json --latex lin.tex --html lin.html
run bake derive "$m/puma560.yaml" --bake non-inertial --namespace robots::puma --cpp p.hpp --c p.h --python p.py \
  --matlab pumadyn.m
run bake-all derive "$m/ur5.urdf" --bake all --cpp u.hpp --matlab -
run bad-bake derive "$m/puma560.yaml" --bake nosuch --stats --json j.json
run bad-namespace derive "$m/puma560.yaml" --namespace 1abc --cpp p.hpp
run urdf-lock derive "$m/panda.urdf" --lock joint7=0.5 --tip link7 -q --cpp p.hpp --json p.json
run simplify-always derive "$m/scara.yaml" --simplify always
run built-in derive --pdf b.pdf --latex b.tex
run json-stdout derive "$m/two_link_general.yaml" --json -
run check-expected check "$m/two_link_general.yaml" "$m/two_link_general.expected.yaml"
run simulate simulate "$m/two_link_general.yaml" --to "pi/2, pi/2" --via "0.3,0.2; 0.5,0.9" --via-times "0.5,1.2" \
  --duration 2 --profile quintic --controller pd --gains 50 --out run.csv --evaluator tape
run simulate-trapezoid simulate "$m/three_link_planar.yaml" --to "1,1,1" --duration 1 --profile trapezoid \
  --cruise 1.8 --controller computed-torque --noise 0.01 --mismatch m1=1.1 --out run.csv --evaluator tape
run simulate-free simulate "$src/tests/simulate/pendulum_damped.yaml" --free --from 0.3 --duration 1 --out - \
  --evaluator tape
run simulate-underactuated simulate "$m/cart_pole.yaml" --to 0.5 --from "0, 0.1" --duration 1 --out run.csv \
  --evaluator tape
run simulate-bad simulate "$m/two_link_general.yaml" --to "1,1" --via-times 0.5
run simulate-plot simulate "$m/two_link_planar.yaml" --to "1, -1" --duration 1 --out run.csv --plot run.png
run simulate-quiet simulate "$m/two_link_planar.yaml" --to "1, -1" --duration 1 --out - -q --evaluator tape
# identify: on the data of one simulate run, with the options that change the fit.
(cd "$work" && "$new" simulate "$m/two_link_planar.yaml" --via "1, -1; -0.5, 2" --to "0.3, -0.7" --duration 3 \
  --noise 0.01 --out "$work/id.csv" -q --evaluator tape)
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i !~ /_ddot$/) keep[i] = 1 }
  { s = ""; for (i = 1; i <= NF; ++i) if (keep[i]) s = s (s == "" ? "" : ",") $i; print s }' "$work/id.csv" \
  >"$work/id_no_ddot.csv"
awk -F, -v OFS=, 'NR > 1 { for (i = 2; i <= NF; ++i) $i = 0 } { print }' "$work/id.csv" >"$work/still.csv"
run identify identify "$m/two_link_planar.yaml" "$work/id.csv" --json id.json
run identify-weights identify "$m/two_link_planar.yaml" "$work/id.csv" --weights "1, 2" --json -
run identify-reweight identify "$m/two_link_planar.yaml" "$work/id_no_ddot.csv" --reweight --set g=9.81
run identify-still identify "$m/two_link_planar.yaml" "$work/still.csv"
run identify-bad identify "$m/two_link_planar.yaml" "$m/two_link_planar.yaml"
exit $failed
