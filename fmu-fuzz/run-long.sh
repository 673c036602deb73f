#!/usr/bin/env bash
# Long robustness runs of the EFHC FMU (issue 7): 100,000 fuzz sequences in worker processes,
# a valgrind leak check of a subset, and the 24-hour irregular-sea run. Results go to
# target/fmu-fuzz/ (and are printed). Run from anywhere; takes ~10 min on one free core.
#
#   bash fmu-fuzz/run-long.sh [sequences] [valgrind-sequences] [hours]
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
SEQ="${1:-100000}"
VG="${2:-1000}"
HOURS="${3:-24}"
OUT="$ROOT/target/fmu-fuzz"
mkdir -p "$OUT"
cargo build --release -p efhc --lib
cargo build --release -p fmu-fuzz --bins
# Private copies: another build replacing the .so or the binaries mid-run must not change the run.
BIN="$OUT/bin"
mkdir -p "$BIN"
cp target/release/libefhc.so target/release/fmu-fuzz target/release/long-run "$BIN/"
SO="$BIN/libefhc.so"
rc=0
echo "== fuzz: $SEQ sequences, seed 1"
# exit status 1 = violations found (listed in fuzz.txt)
nice -n 10 "$BIN/fmu-fuzz" --sequences "$SEQ" --seed 1 --batch 5000 --so "$SO" --show 40 >"$OUT/fuzz.txt" || rc=1
grep -E "^(fmu-fuzz|sequences|FMI calls|violations|worker RSS)" "$OUT/fuzz.txt" || true
if command -v valgrind >/dev/null; then
    echo "== valgrind memcheck: $VG sequences in one process, seed 3"
    nice -n 10 valgrind --leak-check=full --show-leak-kinds=definite,indirect \
        --errors-for-leak-kinds=definite,indirect --error-exitcode=9 \
        "$BIN/fmu-fuzz" --in-process --sequences "$VG" --seed 3 --so "$SO" --show 0 \
        >"$OUT/valgrind.out" 2>"$OUT/valgrind.txt" || { s=$?; if [[ $s -eq 9 ]]; then rc=1; fi; }
    grep -E "ERROR SUMMARY|definitely lost|indirectly lost|possibly lost|still reachable" "$OUT/valgrind.txt" || true
else
    echo "== valgrind not installed: the leak check is the worker RSS above"
fi
echo "== long run: $HOURS h"
nice -n 10 "$BIN/long-run" --hours "$HOURS" --so "$SO" | tee "$OUT/long-run.txt" | tail -14 || rc=1
echo "results in $OUT (fuzz.txt, valgrind.txt, long-run.txt)"
exit $rc
