#!/bin/sh
# tests/bench/run.sh: runs every benchmark binary (make bench builds them
# from tests/bench/bench_*.c); each prints "name: value" lines.
# BENCH_RING_T1=0.1 shortens the 60-blade ring runs (default 1 s).
status=0
for b in build/tests/bench_*; do
	[ -x "$b" ] || continue
	echo "# $b"
	"$b" || status=1
done
exit $status
