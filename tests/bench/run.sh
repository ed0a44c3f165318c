#!/bin/sh
# tests/bench/run.sh: runs every benchmark binary (make bench builds them
# from tests/bench/bench_*.c); each prints "name: value" lines.
# BENCH_RING_T1=0.1 shortens the 60-blade ring runs (default 1 s).
# Wall times are the minimum of BENCH_REPEAT runs (default 3; the full
# 60-blade ring runs BENCH_RING_REPEAT times, default 1). Lines with "cb"
# are the Craig-Bampton reduced model (src/bl_reduce.h), the others the
# full finite-element model.
status=0
for b in build/tests/bench_*; do
	[ -x "$b" ] || continue
	echo "# $b"
	"$b" || status=1
done
t0=$(date +%s.%N); ./bladesh scripts/identify-demo.bsh >/dev/null 2>&1 || status=1; awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "diagnose_wall_s: %.3g\n", b - a }'
exit $status
