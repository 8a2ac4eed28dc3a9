#!/usr/bin/env bash
# Same input, same bytes. For each model, every output of `eomgen derive`
# (--cpp, --json, --latex, --c, --python, --html) is first written alone; then all
# together in two orders, with and without --stats, with address-space randomisation on
# and off (`setarch -R`), and with an unrelated library preloaded (LD_PRELOAD),
# must write each file byte for byte the same; the same for --cpp, --json and --latex
# with --regressor --adaptive (base parameters fitted numerically where the geometry
# has decimals); and the summary by each method must be the same in two runs. Fails naming the model, the run and the file that
# differs.
#
# usage: determinism_test.sh EOMGEN WORK_DIR MODEL...
set -uo pipefail
eomgen=$1
work=$2
shift 2
failures=0

preload=""
for lib in /lib/x86_64-linux-gnu/libz.so.1 /usr/lib/x86_64-linux-gnu/libz.so.1 /lib64/libz.so.1; do
    if [[ -e $lib ]]; then preload=$lib; break; fi
done
if [[ -z $preload ]]; then echo "determinism_test: no libz.so.1 to preload" >&2; exit 1; fi
if ! setarch "$(uname -m)" -R true 2>/dev/null; then
    echo "determinism_test: setarch -R cannot run here (personality blocked); runs with randomisation only" >&2
    norandom=""
else
    norandom="setarch $(uname -m) -R"
fi

# derive MODEL DIR LABEL [env/wrapper words...] -- OUTPUTS...: runs eomgen, writing
# each output (cpp, json, latex, c, python, html) as DIR/LABEL.EXT. (--matlab's file name
# is its function's name: target_emitters_test checks it.)
derive() {
    local model=$1 dir=$2 label=$3
    shift 3
    local prefix=()
    while [[ $1 != -- ]]; do prefix+=("$1"); shift; done
    shift
    local args=()
    for o in "$@"; do
        case $o in
            stats) args+=(--stats) ;;
            regressor) args+=(--regressor --adaptive) ;;
            *) args+=("--$o" "$dir/$label.$o") ;;
        esac
    done
    if ! "${prefix[@]}" "$eomgen" derive "$model" --quiet "${args[@]}" >/dev/null 2>"$dir/$label.stderr"; then
        echo "FAIL $model: run '$label' exited with an error:" >&2
        cat "$dir/$label.stderr" >&2
        failures=$((failures + 1))
    fi
}

compare() {  # model dir label outputs... (against run 'alone', or $reference when set)
    local model=$1 dir=$2 label=$3 ref=${reference:-alone}
    shift 3
    for o in "$@"; do
        [[ $o == stats || $o == regressor ]] && continue
        if ! cmp -s "$dir/$ref.$o" "$dir/$label.$o"; then
            echo "FAIL $model: --$o written by run '$label' differs from --$o written by run '$ref'" >&2
            diff "$dir/$ref.$o" "$dir/$label.$o" | head -5 >&2
            failures=$((failures + 1))
        fi
    done
}

for model in "$@"; do
    stem=$(basename "$model")
    stem=${stem%.*}
    dir="$work/$stem"
    rm -rf "$dir"
    mkdir -p "$dir"
    for o in cpp json latex c python html; do derive "$model" "$dir" alone env -- "$o"; done
    # Together, in other orders: each output is written again by at least four other
    # processes (fresh address layouts: these two, then without randomisation and with
    # a preloaded library), each compared with its run alone. A pair of outputs
    # shares nothing that all of them together do not (the code plan, the document
    # plan), so all of them in two orders stand for every combination.
    runs=(
        "all-stats:cpp json latex c python html stats"
        "reversed:html python c latex json cpp"
    )
    for r in "${runs[@]}"; do
        label=${r%%:*}
        read -r -a outs <<<"${r#*:}"
        derive "$model" "$dir" "$label" env -- "${outs[@]}"
        compare "$model" "$dir" "$label" "${outs[@]}"
    done
    if [[ -n $norandom ]]; then
        # shellcheck disable=SC2086
        derive "$model" "$dir" norandom $norandom -- cpp json latex c python html
        compare "$model" "$dir" norandom cpp json latex c python html
    fi
    derive "$model" "$dir" preload env "LD_PRELOAD=$preload" -- cpp json latex c python html
    compare "$model" "$dir" preload cpp json latex c python html
    # With the regressor, its base parameters and the adaptive form (numeric fits
    # where the geometry has decimals): the same bytes in fresh address layouts (the
    # JSON alone, and with a preloaded library) and with randomisation off.
    derive "$model" "$dir" reg-1 env -- regressor cpp json latex
    reference=reg-1
    derive "$model" "$dir" reg-json env -- regressor json
    compare "$model" "$dir" reg-json json
    if [[ -n $norandom ]]; then
        # shellcheck disable=SC2086
        derive "$model" "$dir" reg-norandom $norandom -- regressor latex json cpp
        compare "$model" "$dir" reg-norandom cpp json latex
    fi
    derive "$model" "$dir" reg-preload env "LD_PRELOAD=$preload" -- regressor cpp json latex
    compare "$model" "$dir" reg-preload cpp json latex
    unset reference
    # The summary (stdout) by each method, in two fresh address layouts.
    for method in lagrange newton-euler; do
        for run in 1 2; do
            if ! "$eomgen" derive "$model" --method "$method" >"$dir/summary-$method.$run" 2>/dev/null; then
                echo "FAIL $model: the $method summary exited with an error" >&2
                failures=$((failures + 1))
            elif [[ $run != 1 ]] && ! cmp -s "$dir/summary-$method.1" "$dir/summary-$method.$run"; then
                echo "FAIL $model: the $method summary differs between runs 1 and $run" >&2
                diff "$dir/summary-$method.1" "$dir/summary-$method.$run" | head -5 >&2
                failures=$((failures + 1))
            fi
        done
    done
    echo "determinism: $model checked"
done

if ((failures > 0)); then
    echo "determinism_test: $failures failure(s)" >&2
    exit 1
fi
echo "determinism_test: every output identical in every run"
