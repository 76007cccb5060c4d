#!/bin/sh
# Run shadestep_bench once per thread count (llvmpipe reads LP_NUM_THREADS once per process) and
# print one table with both. Usage: tests/bench/run-bench.sh [BUILD_DIR] [extra Google Benchmark flags]
# e.g. tests/bench/run-bench.sh build --benchmark_repetitions=5 --benchmark_filter=g40
set -eu
build=${1:-build}
[ $# -gt 0 ] && shift
bench="$build/tests/bench/shadestep_bench"
[ -x "$bench" ] || { echo "no $bench: build the target shadestep_bench first" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for n in 1 2; do
  "$bench" --threads=$n --summary="$out/t$n.tsv" --benchmark_repetitions=3 --benchmark_min_time=0.2 "$@" >"$out/t$n.log"
  echo "threads=$n done ($(grep -c real_time "$out/t$n.log" || true) core runs)" >&2
done
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
"$bench" --merge "$out/t1.tsv" "$out/t2.tsv"
