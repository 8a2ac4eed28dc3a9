#!/usr/bin/env bash
# derive_scaling.sh: how the derivation scales with the number of joints.
#
# For every model it times `eomgen derive MODEL --json F.json --cpp F.hpp --latex F.tex`
# (every output at once, the summary to /dev/null) under GNU time (/usr/bin/time -f '%e %M %U %S'),
# REPS times (default 3) with a per-run timeout (default 600 s), and prints a table of the
# median wall time, the median peak resident memory and the median CPU time (user + system:
# eomgen is single-threaded, so CPU time tells how much of a wall time is other load). Models:
#   cad           random spatial chains as a CAD export writes them (random_chain_writer SEED N FILE cad:
#                 6-8 significant digits, oblique axes, rpy, prismatic joints, fixed links, numeric
#                 inertias), seed 1, n = 6 7 9 12 15 moving joints
#   cad-symbolic  the same chains with every inertial parameter a symbol (random_chain_writer ... cad-symbolic)
#   cad-tree      the same links as humanoid-shaped trees (random_chain_writer ... cad-tree): branches of 6
#                 joints, a torso on the base, then alternately an arm on the torso and a leg on the base;
#                 n = 12 18 24 30 (not in the default --series: it takes the better part of an hour)
#   planar        the planar n-link arm, n = 2 ... 14: revolute joints about z, links along x with
#                 symbolic lengths L_i and masses m_i, centre of mass [L_i/2, 0, 0], izz = iyy = m_i L_i^2/12,
#                 gravity [0, -g, 0] (written below, in the format of models/three_link_planar.yaml)
# Then it fits the growth exponent k of t ~ n^k (least squares of ln t against ln n, over the
# points that finished) for each series (and per form of the results where a series changes form:
# with --simplify auto, models up to 4 dof and planar chains up to 7 are brought to the
# lecture's compact form, larger ones kept as shared subexpressions), and compares the operation count of the generated
# inverse_dynamics of the numeric 7-joint CAD chain (eomgen derive MODEL -q --stats) with that of a
# numeric recursive Newton-Euler with dense 3x3 rotations on the same chain (formula below).
#
# Usage: bench/derive_scaling.sh [options] [EOMGEN [RANDOM_CHAIN_WRITER]]
#   (or the environment variables EOMGEN and RANDOM_CHAIN_WRITER)
#   --quick            a subset: cad n = 6 7 9, cad-symbolic n = 6 7, planar n = 2 ... 6
#   --reps N           repetitions per model (default 3; the medians are over these)
#   --timeout S        per-run timeout in seconds (default 600); a run over it is reported as "timeout"
#   --series LIST      comma-separated subset of cad,cad-symbolic,cad-tree,planar (default cad,cad-symbolic,planar)
#   --n-cad LIST, --n-cad-symbolic LIST, --n-cad-tree LIST, --n-planar LIST
#                      the numbers of joints of a series, comma-separated (e.g. --n-planar 2,4,8)
#   --derive-option OPT  an extra option for the timed `eomgen derive` runs (repeatable), e.g.
#                      --derive-option --simplify=never or --derive-option --method=newton-euler
#   --no-skip          after a timeout, still run the larger n of that series (by default they are
#                      reported as "skipped": they would only time out as well)
#   --no-ops           leave out the operation-count comparison
#   --workdir DIR      keep the models and outputs in DIR (default: a temporary directory, removed)
# From a build tree: cmake --build build --target bench_scaling
set -uo pipefail

usage() { sed -n '2,/^set -uo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; }
die() { echo "derive_scaling.sh: $*" >&2; exit 2; }

reps=3
timeout_s=600
quick=0
series_list="cad,cad-symbolic,planar"
skip_after_timeout=1
ops=1
workdir=""
positional=()
n_cad=""; n_cad_symbolic=""; n_cad_tree=""; n_planar=""
derive_options=()
while [ $# -gt 0 ]; do
  case "$1" in
    --reps|--timeout|--series|--n-cad|--n-cad-symbolic|--n-cad-tree|--n-planar|--derive-option|--workdir)
      [ $# -ge 2 ] || die "$1 needs a value" ;;
  esac
  case "$1" in
    --quick) quick=1 ;;
    --reps) reps="$2"; shift ;;
    --timeout) timeout_s="$2"; shift ;;
    --series) series_list="$2"; shift ;;
    --n-cad) n_cad="$2"; shift ;;
    --n-cad-symbolic) n_cad_symbolic="$2"; shift ;;
    --n-cad-tree) n_cad_tree="$2"; shift ;;
    --n-planar) n_planar="$2"; shift ;;
    --derive-option) derive_options+=("$2"); shift ;;
    --no-skip) skip_after_timeout=0 ;;
    --no-ops) ops=0 ;;
    --workdir) workdir="$2"; shift ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "derive_scaling.sh: unknown option $1" >&2; usage >&2; exit 2 ;;
    *) positional+=("$1") ;;
  esac
  shift
done
EOMGEN="${positional[0]:-${EOMGEN:-}}"
RANDOM_CHAIN_WRITER="${positional[1]:-${RANDOM_CHAIN_WRITER:-}}"

[ -n "$EOMGEN" ] && [ -x "$EOMGEN" ] || die "no eomgen binary (argument 1 or EOMGEN): '$EOMGEN'"
[ -n "$RANDOM_CHAIN_WRITER" ] && [ -x "$RANDOM_CHAIN_WRITER" ] ||
  die "no random_chain_writer binary (argument 2 or RANDOM_CHAIN_WRITER): '$RANDOM_CHAIN_WRITER'"
# GNU time (the Debian package 'time'; the shell keyword and BSD time have no -f).
[ -x /usr/bin/time ] && /usr/bin/time -f '%e %M' -o /dev/null true 2>/dev/null ||
  die "needs GNU time as /usr/bin/time (apt-get install time; scripts/install-deps.sh installs it)"
command -v timeout >/dev/null || die "needs timeout (coreutils)"
[[ "$reps" =~ ^[1-9][0-9]*$ ]] || die "--reps needs a positive integer"
[[ "$timeout_s" =~ ^[1-9][0-9]*$ ]] || die "--timeout needs a positive integer (seconds)"

if [ -z "$workdir" ]; then
  workdir="$(mktemp -d "${TMPDIR:-/tmp}/derive_scaling.XXXXXX")"
  trap 'rm -rf "$workdir"' EXIT
  trap 'exit 130' INT TERM
else
  mkdir -p "$workdir" || die "cannot create $workdir"
fi

if [ "$quick" -eq 1 ]; then
  cad_n=(6 7 9); cad_symbolic_n=(6 7); cad_tree_n=(6 12); planar_n=(2 3 4 5 6)
else
  cad_n=(6 7 9 12 15); cad_symbolic_n=(6 7 9 12 15); cad_tree_n=(12 18 24 30); planar_n=(2 3 4 5 6 7 8 9 10 11 12 13 14)
fi
for v in n_cad n_cad_symbolic n_cad_tree n_planar; do
  [ -z "${!v}" ] || [[ "${!v}" =~ ^[1-9][0-9]*(,[1-9][0-9]*)*$ ]] || die "--${v//_/-} needs comma-separated positive integers"
done
[ -z "$n_cad" ] || IFS=',' read -r -a cad_n <<<"$n_cad"
[ -z "$n_cad_symbolic" ] || IFS=',' read -r -a cad_symbolic_n <<<"$n_cad_symbolic"
[ -z "$n_cad_tree" ] || IFS=',' read -r -a cad_tree_n <<<"$n_cad_tree"
[ -z "$n_planar" ] || IFS=',' read -r -a planar_n <<<"$n_planar"
seed=1

# The planar n-link arm (models/three_link_planar.yaml, extended to n links).
planar_yaml() {
  local n=$1 i
  echo "name: planar_$n"
  echo "title: Planar ${n}R arm, slender uniform links"
  echo "gravity: [0, -g, 0]"
  echo "parameters:"
  for ((i = 1; i <= n; i++)); do
    echo "  m$i: {value: 1.0, latex: 'm_{$i}', doc: 'mass of link $i'}"
    echo "  L$i: {value: 1.0, latex: 'L_{$i}', doc: 'length of link $i'}"
  done
  echo "  g: {value: 9.81, doc: 'acceleration of gravity'}"
  echo "links:"
  for ((i = 1; i <= n; i++)); do
    echo "  - name: link$i"
    echo "    joint: {name: theta$i, type: revolute, axis: [0, 0, 1]}"
    if [ "$i" -eq 1 ]; then echo "    origin: {xyz: [0, 0, 0]}"; else echo "    origin: {xyz: [L$((i - 1)), 0, 0]}"; fi
    echo "    mass: m$i"
    echo "    com: [L$i/2, 0, 0]"
    echo "    inertia: {ixx: 0, iyy: m$i*L$i^2/12, izz: m$i*L$i^2/12}"
  done
}

# Moving joints of a model file, in order: one letter per joint (r revolute, p prismatic).
joint_sequence() {
  grep 'joint:' "$1" | grep -o 'type: *[a-z]*' | awk '{ t = $2 } t == "revolute" || t == "continuous" { s = s "r" } t == "prismatic" { s = s "p" } END { print s }'
}

median() { # FORMAT; numbers on stdin, one a line
  sort -g | awk -v fmt="$1" '{ v[NR] = $1 } END { if (NR == 0) exit; printf fmt "\n", NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

rows=()    # "series|model|n|form|median_s|median_MB|runs"
points=()  # "series form n seconds" for the fits

# run_model SERIES MODEL_FILE N: REPS timed runs; prints nothing, appends to rows/points;
# returns 1 if a run timed out.
run_model() {
  local series=$1 model=$2 n=$3 name out tf errf rc r secs=() mbs=() cpus=() status="" line f
  name=$(basename "$model" .yaml)
  out="$workdir/out_$name"
  for ((r = 1; r <= reps; r++)); do
    tf="$workdir/time_$name.$r"
    errf="$workdir/stderr_$name.$r"
    /usr/bin/time -f '%e %M %U %S' -o "$tf" timeout "$timeout_s" \
      "$EOMGEN" derive "$model" --json "$out.json" --cpp "$out.hpp" --latex "$out.tex" ${derive_options[@]+"${derive_options[@]}"} \
      >/dev/null 2>"$errf"
    rc=$?
    if [ "$rc" -eq 124 ]; then status="timeout"; break; fi
    if [ "$rc" -ne 0 ]; then
      status="error(rc=$rc)"
      echo "  $name run $r failed (exit status $rc):" >&2
      tail -n 5 "$errf" | sed 's/^/    /' >&2
      break
    fi
    line=$(tail -n 1 "$tf")
    read -r -a f <<<"$line"  # wall s, peak kB, user s, system s
    secs+=("${f[0]}")
    mbs+=("$(awk -v kb="${f[1]}" 'BEGIN { printf "%.1f", kb / 1024 }')")
    cpus+=("$(awk -v u="${f[2]}" -v y="${f[3]}" 'BEGIN { printf "%.2f", u + y }')")
    echo "  $name run $r: ${secs[-1]} s, ${mbs[-1]} MB, CPU ${cpus[-1]} s" >&2
  done
  # The form of the results: the JSON has "subexpressions" when they are kept shared
  # (--simplify auto: simplified for up to 4 dof, and planar chains up to 7, while small).
  local form="-"
  if [ -f "$out.json" ] && [ "${#secs[@]}" -gt 0 ]; then
    if grep -q -m1 '"subexpressions"' "$out.json"; then form="shared"; else form="simplified"; fi
  fi
  local runs="${secs[*]:-}"
  if [ -n "$status" ]; then
    rows+=("$series|$name|$n|$form|$status|-|-|${runs:+$runs, then }$status")
    [ "$status" = "timeout" ] && return 1
    return 0
  fi
  local ms mm mc
  ms=$(printf '%s\n' "${secs[@]}" | median %.2f)
  mm=$(printf '%s\n' "${mbs[@]}" | median %.1f)
  mc=$(printf '%s\n' "${cpus[@]}" | median %.2f)
  rows+=("$series|$name|$n|$form|$ms|$mm|$mc|$runs")
  points+=("$series $form $n $ms")
  return 0
}

run_series() {
  local series=$1; shift
  local n model timed_out=0
  for n in "$@"; do
    case "$series" in
      planar) model="$workdir/planar_$n.yaml"; planar_yaml "$n" >"$model" ;;
      *) model="$workdir/${series//-/_}_${seed}_$n.yaml"
         "$RANDOM_CHAIN_WRITER" "$seed" "$n" "$model" "$series" || die "random_chain_writer $seed $n failed" ;;
    esac
    if [ "$timed_out" -eq 1 ] && [ "$skip_after_timeout" -eq 1 ]; then
      rows+=("$series|$(basename "$model" .yaml)|$n|-|skipped|-|-|a smaller n timed out")
      continue
    fi
    echo "$series n=$n ($(basename "$model")):" >&2
    run_model "$series" "$model" "$n" || timed_out=1
  done
}

echo "eomgen: $EOMGEN; $reps runs per model, timeout $timeout_s s; files in $workdir" >&2
IFS=',' read -r -a selected <<<"$series_list"
for s in "${selected[@]}"; do
  case "$s" in
    cad) run_series cad "${cad_n[@]}" ;;
    cad-symbolic) run_series cad-symbolic "${cad_symbolic_n[@]}" ;;
    cad-tree) run_series cad-tree "${cad_tree_n[@]}" ;;
    planar) run_series planar "${planar_n[@]}" ;;
    *) die "unknown series '$s' (cad, cad-symbolic, cad-tree, planar)" ;;
  esac
done

echo
echo "eomgen derive MODEL --json --cpp --latex${derive_options[*]+ ${derive_options[*]}}: median of $reps runs (timeout $timeout_s s)"
{
  echo "series|model|n|form|median s|median peak MB|median CPU s|runs (wall s)"
  printf '%s\n' "${rows[@]}"
} | awk -F'|' '{ for (i = 1; i <= NF; i++) { c[NR, i] = $i; if (length($i) > w[i]) w[i] = length($i) } }
  END { for (r = 1; r <= NR; r++) { line = ""; for (i = 1; i <= 8; i++) line = line sprintf(i < 8 ? "%-" w[i] "s  " : "%s", c[r, i]); print line } }'

echo
echo "growth: least squares of ln t against ln n (t ~ n^k) and of ln t against n (t ~ b^n), finished runs only;"
echo "a series whose results change form (simplified / shared) is also fitted per form"
fit() { # SERIES FORM ("" for any) LABEL
  printf '%s\n' "${points[@]}" | awk -v s="$1" -v f="$2" -v label="$3" '
    $1 == s && (f == "" || $2 == f) && $4 > 0 {
      x = log($3); y = log($4); N++; sx += x; sy += y; sxx += x * x; sxy += x * y
      sn += $3; snn += $3 * $3; sny += $3 * y; lo = (lo == "" || $3 < lo) ? $3 : lo; hi = $3 }
    END {
      if (N < 2) { printf "  %-26s fewer than two finished points: no fit\n", label; exit }
      k = (N * sxy - sx * sy) / (N * sxx - sx * sx)
      b = (N * sny - sn * sy) / (N * snn - sn * sn)
      printf "  %-26s k = %.2f   (b = %.2f per joint)   from %d points, n = %d..%d\n", label, k, exp(b), N, lo, hi
    }'
}
for s in "${selected[@]}"; do
  fit "$s" "" "$s"
  forms=$(printf '%s\n' "${points[@]}" | awk -v s="$s" '$1 == s { print $2 }' | sort -u)
  if [ "$(wc -l <<<"$forms")" -gt 1 ]; then
    for f in $forms; do fit "$s" "$f" "$s, $f only"; done
  fi
done

[ "$ops" -eq 1 ] || exit 0

# Operation counts: the generated inverse_dynamics against a numeric recursive Newton-Euler.
#
# The classic recursive Newton-Euler of Luh, Walker and Paul (1980; J. Y. S. Luh, M. W. Walker,
# R. P. C. Paul, "On-line computational scheme for mechanical manipulators", ASME J. Dyn. Syst.
# Meas. Control 102, 69-76), in link coordinates, with generic (dense, non-sparse) data: every
# rotation a full 3x3 matrix, every axis, offset, centre of mass and inertia a full vector or
# matrix, no zero or one exploited, each product counted as a multiplication (also by a constant)
# and each sum or difference as an addition. Cross product 6 mul 3 add; 3x3 matrix times vector
# 9 mul 6 add; vector sum 3 add; dot product 3 mul 2 add. Fixed links are merged into their parent
# beforehand (constant transforms and inertias, no run-time cost). Frame i is link i's; R_i takes
# frame i-1 to frame i, z_i the joint axis, p_i the fixed offset from origin i-1 to the joint
# (in frame i-1), c_i the centre of mass and I_i the inertia about it (frame i).
#
# Revolute joint i, per joint:
#   R_i = Rot(z_i, q_i)' R_fixed'  (Rodrigues c I - s [z]x + (1-c) z z', z z' constant:
#                                   9 mul 10 add; times the constant 3x3: 27 mul 18 add)  36 mul  28 add, sin and cos
#   w_i    = R_i w_(i-1) + z qd                                                           12 mul   9 add
#   wd_i   = R_i wd_(i-1) + z qdd + w_i x (z qd)                                          18 mul  15 add
#   vd_i   = R_i (vd_(i-1) + wd_(i-1) x p_i + w_(i-1) x (w_(i-1) x p_i))                  27 mul  21 add
#   vcd_i  = vd_i + wd_i x c_i + w_i x (w_i x c_i)                                        18 mul  15 add
#   F_i    = m_i vcd_i                                                                     3 mul   0 add
#   N_i    = I_i wd_i + w_i x (I_i w_i)                                                   24 mul  18 add
#   f_i    = R_(i+1)' f_(i+1) + F_i                                                        9 mul   9 add
#   n_i    = R_(i+1)' n_(i+1) + c_i x F_i + p_(i+1) x (R_(i+1)' f_(i+1)) + N_i            21 mul  21 add
#   tau_i  = z . n_i                                                                       3 mul   2 add
#                                                                              total     171 mul 138 add
# Prismatic joint i (R_i = R_fixed' constant, r = d z the joint displacement):
#   w_i, wd_i = R_i w_(i-1), R_i wd_(i-1)                                                 18 mul  12 add
#   vd_i   = R_i (vd_(i-1) + wd_(i-1) x p_i + w_(i-1) x (w_(i-1) x p_i)) + wd_i x r
#            + w_i x (w_i x r) + 2 w_i x (z qd) + z qdd      (r = d z: 3 mul)              63 mul  45 add
#   vcd_i, F_i, N_i as above                                                              45 mul  33 add
#   f_i, n_i as above, tau_i = z . f_i                                                    33 mul  32 add
#   the parent's moment transfer gains r x f_i: R_i' (n_i + r x f_i)    (if it has a moving parent)  6 mul 6 add
#                                                                              total     165 mul 128 add
# Ends of the chain (w_0 = wd_0 = 0, vd_0 = -gravity, nothing beyond link n):
#   first joint revolute: w_1 = z qd, wd_1 = z qdd, vd_1 = R_1 vd_0                      -42 mul -39 add
#   first joint prismatic: w_1 = wd_1 = 0, N_1 = 0, vd_1 = R_1 vd_0 + z qdd             -111 mul -81 add
#   last joint: f_n = F_n, n_n = c_n x F_n + N_n                                         -24 mul -24 add
# An all-revolute chain: 171 n - 66 mul, 138 n - 63 add, 2 n sin/cos.
rne_count() { # joint letters (r/p) -> "mul add calls"
  awk -v s="$1" 'BEGIN {
    n = length(s); mul = 0; add = 0; calls = 0
    for (i = 1; i <= n; i++) {
      j = substr(s, i, 1)
      if (j == "r") { mul += 171; add += 138; calls += 2 }
      else { mul += 159; add += 122; if (i > 1) { mul += 6; add += 6 } }
    }
    if (substr(s, 1, 1) == "r") { mul -= 42; add -= 39 } else { mul -= 111; add -= 81 }
    mul -= 24; add -= 24
    print mul, add, calls
  }'
}

ops_n=7
ops_model="$workdir/cad_${seed}_$ops_n.yaml"
[ -f "$ops_model" ] || "$RANDOM_CHAIN_WRITER" "$seed" "$ops_n" "$ops_model" cad || die "random_chain_writer failed"
joints=$(joint_sequence "$ops_model")
stats_line=$(timeout "$timeout_s" "$EOMGEN" derive "$ops_model" -q --stats 2>&1 >/dev/null | grep -m1 'inverse_dynamics:')
read -r rne_mul rne_add rne_calls <<<"$(rne_count "$joints")"
echo
n_rev=$(awk -v s="$joints" 'BEGIN { print gsub(/r/, "", s) }')
n_pri=$(awk -v s="$joints" 'BEGIN { print gsub(/p/, "", s) }')
echo
echo "operations, numeric CAD chain seed $seed, $ops_n joints ($n_rev revolute, $n_pri prismatic, in order $joints):"
echo "  eomgen inverse_dynamics (generated C++):   ${stats_line#*inverse_dynamics: }"
echo "  numeric recursive Newton-Euler, dense 3x3: $rne_mul mul, $rne_add add, $rne_calls sin/cos calls"
echo "    (Luh-Walker-Paul 1980 counted with generic data, see the script: per revolute joint 171 mul 138 add,"
echo "    per prismatic joint 159 mul 122 add + 6 mul 6 add if it has a moving parent; first joint"
echo "    -42 mul -39 add if revolute, -111 mul -81 add if prismatic; last joint -24 mul -24 add;"
echo "    an all-revolute chain 171n-66 mul, 138n-63 add)"
