#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for RUNS executions (default one
# million) on a seed corpus made from the sample sessions and the built-in data. Findings are written to
# fuzz/findings/; keep each as a regression input under tests/fuzz_regressions/.
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${RUNS:-1000000}
BUILD=${BUILD:-build-fuzz}
if [ ! -f "$BUILD/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAGEWALK_FUZZ=ON \
    -DAGEWALK_BUILD_TESTS=OFF -DAGEWALK_BUILD_BENCH=OFF
fi
cmake --build "$BUILD" -j "$(nproc)"
mkdir -p fuzz/findings
corpus() {  # target -> seed files
  case "$1" in
    session) ls sample_sessions/*.agewalk.json ;;
    gait) ls data/profiles/*.json sample_sessions/*.gait.json ;;
    pattern) ls data/patterns/*.json ;;
    speed_law) ls data/speed_laws/*.json ;;
    bvh|mot|c3d) ls "$BUILD"/seed."$1" ;;
    c3d_file) ls "$BUILD"/seed.c3d tests/data/c3d-samples/*.c3d ;;
  esac
}
# Inputs up to 64 KiB for the JSON loaders; 4 KiB for the export readers, whose seeds are large and
# whose structure is explored better (and a million runs finish in minutes) with short inputs.
max_len() { case "$1" in bvh|mot|c3d) echo 4096 ;; c3d_file) echo 16384 ;; *) echo 65536 ;; esac; }
# Seeds for the readers: real exports.
"$BUILD"/bin/agewalk-cli export --subject age=30 --strides 2 --to bvh --output "$BUILD/seed.bvh" >/dev/null 2>&1 || \
  build/bin/agewalk-cli export --subject age=30 --strides 2 --to bvh --output "$BUILD/seed.bvh" >/dev/null
for f in mot c3d; do
  "$BUILD"/bin/agewalk-cli export --subject age=30 --strides 2 --to $f --output "$BUILD/seed.$f" >/dev/null 2>&1 || \
    build/bin/agewalk-cli export --subject age=30 --strides 2 --to $f --output "$BUILD/seed.$f" >/dev/null
done
for t in session gait pattern speed_law bvh mot c3d c3d_file; do
  dir="$BUILD/corpus-$t"
  mkdir -p "$dir"
  for s in $(corpus $t); do cp "$s" "$dir/"; done
  echo "== fuzz_$t: $RUNS runs"
  "$BUILD/bin/fuzz_$t" -runs="$RUNS" -max_len="$(max_len $t)" -timeout=10 -artifact_prefix="fuzz/findings/$t-" \
    -print_final_stats=1 "$dir" 2>&1 | grep -E "stat::number_of_executed_units|Done|ERROR|SUMMARY" || true
done
