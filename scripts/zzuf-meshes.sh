#!/usr/bin/env bash
# Mutation test of `charcoal render` on PLY meshes (docs/robustness.md): zzuf flips bits of a binary and an
# ASCII PLY sphere (tests/data/meshes) with seeds 1..SEEDS at ratios 0.0001..0.01, and every mutant is
# rendered with a 15 s limit. Prints one table row per input kind: exit 0, exit 1 with a message, crash
# (a signal or another exit code), hang (killed at 15 s), and cases that left a file behind.
#   scripts/zzuf-meshes.sh [CHARCOAL] [SEEDS] [WORK_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
charcoal="${1:-$root/build/bin/charcoal}"
seeds="${2:-200}"
work="${3:-$(mktemp -d)}"
command -v zzuf >/dev/null || { echo "zzuf-meshes: zzuf is not installed (scripts/install-deps.sh)" >&2; exit 1; }
mkdir -p "$work"

echo "| input | cases | exit 0 | exit 1 + message | crash | hang | left output | slowest |"
echo "|---|---|---|---|---|---|---|---|"
for kind in binary ascii; do
    seed_file="$root/tests/data/meshes/sphere_$kind.ply"
    ok=0 refused=0 crashed=0 hung=0 left=0 slowest=0
    for seed in $(seq 1 "$seeds"); do
        case_dir="$work/$kind-$seed"
        mkdir -p "$case_dir"
        zzuf -s "$seed" -r 0.0001:0.01 cat "$seed_file" > "$case_dir/in.ply"
        start=$(date +%s%N)
        set +e
        timeout -s KILL 15 "$charcoal" render "$case_dir/in.ply" -o "$case_dir/out.png" --size 64x64 -q \
            > "$case_dir/stdout" 2> "$case_dir/stderr"
        rc=$?
        set -e
        ms=$(( ($(date +%s%N) - start) / 1000000 ))
        [ "$ms" -gt "$slowest" ] && slowest=$ms
        if [ "$rc" -eq 0 ]; then
            ok=$((ok + 1))
        elif [ "$rc" -eq 137 ]; then
            hung=$((hung + 1)); echo "hang: $case_dir" >&2
        elif [ "$rc" -eq 1 ] && grep -q "error: " "$case_dir/stderr" && [ "$(wc -l < "$case_dir/stderr")" -eq 1 ]; then
            refused=$((refused + 1))
        else
            crashed=$((crashed + 1)); echo "crash (exit $rc): $case_dir" >&2
        fi
        if [ "$rc" -ne 0 ] && [ -n "$(ls -A "$case_dir" | grep -v -e '^in.ply$' -e '^stdout$' -e '^stderr$')" ]; then
            left=$((left + 1)); echo "left output: $case_dir" >&2
        fi
    done
    echo "| $kind PLY | $seeds | $ok | $refused | $crashed | $hung | $left | ${slowest} ms |"
done
