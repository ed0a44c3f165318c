#!/bin/sh
# tests/fuzz/run.sh DIR SECONDS NAME...: runs each libFuzzer harness DIR/fuzz_NAME
# for SECONDS on a copy of its seed corpus (DIR/corpus-NAME), one process at
# a time (but FUZZ_JOBS), and prints "fuzz_NAME_execs: N", "fuzz_NAME_cov: N" and
# "fuzz_NAME_ft: N" (libFuzzer's final figures). A crash, leak, timeout or
# sanitizer report leaves its input as DIR/crash-NAME-* (or leak-, timeout-,
# oom-) and makes the exit status 1. The log of each run is DIR/NAME.log.
# FUZZ_JOBS=N (default 1) runs up to N harnesses at a time (each is one
# process bounded by SECONDS: make check-all runs 2 on 2 cores); the figures
# are printed in the order of the names either way.
dir=$(cd "$1" && pwd) || exit 1
secs=$2
shift 2
top=$(pwd)
status=0
npass=0
nfail=0
sym=/usr/lib/llvm-14/bin/llvm-symbolizer
[ -x "$sym" ] && export ASAN_SYMBOLIZER_PATH="$sym"
jobs=${FUZZ_JOBS:-1}
# fuzz NAME: one harness's run; its exit status in DIR/NAME.rc
fuzz() {
	n=$1
	rm -f "$dir/$n.rc"
	rm -rf "$dir/corpus-$n"
	cp -r "$top/tests/fuzz/corpus/$n" "$dir/corpus-$n" || exit 1
	dict=""
	[ -f "$top/tests/fuzz/$n.dict" ] && dict="-dict=$top/tests/fuzz/$n.dict"
	regress=""
	[ -d "$top/tests/fuzz/regress/$n" ] && regress="$top/tests/fuzz/regress/$n"
	mkdir -p "$dir/tmp-$n" || exit 1
	# shellcheck disable=SC2086
	TMPDIR="$dir/tmp-$n" FUZZ_LANG_DATA="$top/tests/fuzz/corpus/record:$top/tests/fuzz/corpus/table" "$dir/fuzz_$n" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
		-close_fd_mask=1 -artifact_prefix="$dir/" $dict "$dir/corpus-$n" $regress \
		</dev/null >"$dir/$n.log" 2>&1
	echo $? >"$dir/$n.rc"
	rm -rf "$dir/tmp-$n"    # libFuzzer ends with _exit: no atexit clean-up
}
running=0
for n in "$@"; do
	if [ "$jobs" -gt 1 ]; then
		if [ $running -ge "$jobs" ]; then
			wait
			running=0
		fi
		fuzz "$n" &
		running=$((running + 1))
	else
		fuzz "$n"
	fi
done
wait
for n in "$@"; do
	rc=$(cat "$dir/$n.rc" 2>/dev/null || echo 127)
	execs=$(awk '/^stat::number_of_executed_units:/ { print $2 }' "$dir/$n.log")
	final=$(grep -a -E '^#[0-9]+[[:space:]]+(DONE|pulse|NEW|REDUCE|INITED)' "$dir/$n.log" | tail -n 1)
	cov=$(echo "$final" | sed -n 's/.* cov: \([0-9]*\).*/\1/p')
	ft=$(echo "$final" | sed -n 's/.* ft: \([0-9]*\).*/\1/p')
	echo "fuzz_${n}_execs: ${execs:-0}"
	echo "fuzz_${n}_cov: ${cov:-0}"
	echo "fuzz_${n}_ft: ${ft:-0}"
	if [ "$rc" -ne 0 ]; then
		echo "fuzz_$n: FAILED (exit status $rc); see $dir/$n.log and the input $(ls "$dir"/crash-* "$dir"/leak-* "$dir"/timeout-* "$dir"/oom-* 2>/dev/null | tail -n 1)" >&2
		status=1
		nfail=$((nfail + 1))
	else
		npass=$((npass + 1))
	fi
done
echo "$npass passed, $nfail failed"
exit $status
