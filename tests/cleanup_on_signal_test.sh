#!/usr/bin/env bash
# A signal that stops eomgen (Ctrl-C, `kill`, a CI timeout) takes its temporary
# directories and its helper programs with it. pdflatex and the C++ compiler are
# replaced by programs that never finish; eomgen is stopped with SIGTERM and SIGHUP
# while each runs, and then: it ended by that signal, the temporary or build
# directory it was using is gone, and the helper is no longer running.
#
# usage: cleanup_on_signal_test.sh EOMGEN MODEL WORK_DIR
set -uo pipefail
eomgen=$1
model=$2
work=$3
rm -rf "$work"
mkdir -p "$work/bin" "$work/tmp" "$work/cache"
chmod 700 "$work/cache"
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# The helpers: each sleeps with a duration no other process uses, to be found again.
cat > "$work/bin/pdflatex" <<'SCRIPT'
#!/bin/sh
exec sleep 3001
SCRIPT
cat > "$work/bin/slow-c++" <<'SCRIPT'
#!/bin/sh
if [ "$1" = "--version" ]; then echo "slow-c++ 1.0"; exit 0; fi
exec sleep 3002
SCRIPT
chmod +x "$work/bin/pdflatex" "$work/bin/slow-c++"

# stop SIGNAL HELPER_PATTERN DIR_GLOB LABEL -- COMMAND...: runs COMMAND in the
# background, waits (up to 60 s) until the helper runs, sends SIGNAL, and checks.
stop() {
    local signal=$1 helper=$2 glob=$3 label=$4
    shift 5
    "$@" >"$work/$label.log" 2>&1 &
    local pid=$!
    local i
    for ((i = 0; i < 600; ++i)); do
        pgrep -f "$helper" >/dev/null && break
        sleep 0.1
    done
    if ! pgrep -f "$helper" >/dev/null; then
        fail "$label: the helper '$helper' never started"
        cat "$work/$label.log" >&2
        kill -KILL "$pid" 2>/dev/null
        wait "$pid" 2>/dev/null
        return
    fi
    # shellcheck disable=SC2086
    if ! compgen -G "$glob" >/dev/null; then fail "$label: no directory $glob while the helper ran"; fi
    kill -"$signal" "$pid"
    wait "$pid"
    local status=$?
    local expected=$((128 + $(kill -l "$signal")))
    [[ $status -eq $expected ]] || fail "$label: exit status $status, expected $expected (stopped by SIG$signal)"
    sleep 0.2
    if compgen -G "$glob" >/dev/null; then fail "$label: left behind: $(compgen -G "$glob" | tr '\n' ' ')"; fi
    if pgrep -f "$helper" >/dev/null; then
        fail "$label: the helper is still running"
        pkill -KILL -f "$helper"
    fi
    echo "$label: stopped by SIG$signal, nothing left behind"
}

# (Not SIGINT: a shell script starts background jobs with SIGINT ignored, and an
# ignored signal stays ignored, as it should.)
for signal in TERM HUP; do
    stop "$signal" "sleep 3001" "$work/tmp/eomgen-pdf-*" "pdf-$signal" -- \
        env PATH="$work/bin:$PATH" TMPDIR="$work/tmp" "$eomgen" derive "$model" -q --pdf "$work/out.pdf"
    [[ -e $work/out.pdf ]] && fail "pdf-$signal: an output was written"
    stop "$signal" "sleep 3002" "$work/cache/build-*" "compile-$signal" -- \
        env CXX="$work/bin/slow-c++" TMPDIR="$work/tmp" "$eomgen" simulate "$model" --to 'pi/2, pi/2' --duration 1 -q \
        --cache-dir "$work/cache"
done
[[ -z "$(ls -A "$work/tmp")" ]] || fail "temporary files left in TMPDIR: $(ls -A "$work/tmp" | tr '\n' ' ')"

if ((failures)); then
    echo "cleanup_on_signal_test: $failures failure(s)" >&2
    exit 1
fi
echo "cleanup_on_signal_test: passed"
