#!/bin/sh
# tests/sh/fuzz.sh: the fuzz harnesses, built with the normal compiler and
# tests/fuzz/driver.c (make fuzz-replay-build, no clang needed), replay the
# seed corpus and every regression input (crashes found by fuzzing, fixed
# since); each harness must finish with exit status 0.
NAME=fuzz
. tests/shlib.sh
top=$(pwd)
make -s fuzz-replay-build >"$tmp/make.log" 2>&1 || { fail fuzz-replay-build "$(tail -n 3 "$tmp/make.log")"; exit 1; }
export FUZZ_LANG_DATA="$top/tests/fuzz/corpus/record:$top/tests/fuzz/corpus/table"
for n in lang record table; do
	for d in corpus regress; do
		dir=$top/tests/fuzz/$d/$n
		count=$(find "$dir" -type f | wc -l)
		TMPDIR=$tmp "$top/build/replay/fuzz_$n" "$dir" </dev/null >/dev/null 2>"$tmp/err"
		rc=$?
		if [ $rc -eq 0 ]; then
			pass "fuzz-$n-$d"
		else
			fail "fuzz-$n-$d" "exit status $rc on $count inputs: $(tail -n 2 "$tmp/err" | tr '\n' '|')"
		fi
	done
done
if [ -z "$(ls -A "$tmp" | grep -v '^err$\|^make.log$')" ]; then
	pass fuzz-scratch-removed
else
	fail fuzz-scratch-removed "left in TMPDIR: $(ls "$tmp")"
fi
