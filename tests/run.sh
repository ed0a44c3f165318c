#!/bin/sh
# tests/run.sh: the whole test suite. Run from the top directory (make check).
# Every check prints "PASS name", "FAIL name: why", or "SKIP name: why" when
# it cannot run here (a missing tool); the skips are shown and counted, and
# the last line is the count, "N passed, N failed, N skipped".
#   unit tests      build/tests/test_*            (C, one binary per module)
#   golden tests    tests/golden/NAME.bsh         (stdout, stderr, exit status)
#   shell tests     tests/sh/*.sh                 (man pages, REPL, scripts)
# Optional argument: a pattern; only tests whose name contains it run.
# Environment (all optional; unset, the suite runs as described above):
#   TEST_TIMEOUT=S   seconds each test may take (300)
#   TEST_JOBS=N      lanes for the shell tests (2)
#   TEST_SKIP="a b"  shell tests not to run (tests/sh/a.sh, tests/sh/b.sh);
#                    each is named on stderr as skipped
#   TEST_OVERLAP=1   start the shell-test lanes but one at once, beside the
#                    unit, golden and bad-input tests (which run one at a
#                    time); the remaining lane joins after them (CI: the
#                    suite in less time on 2 cores, same checks and output)
#   TEST_ALONE="t"   with TEST_OVERLAP, the unit tests named (build/tests/t)
#                    run first, before the lanes start: tests that time a
#                    terminal and may fail on a busy machine

top=$(pwd)
pat=${1:-}
log=${TMPDIR:-/tmp}/bladesh-tests.$$
mkdir -p "$log"
trap 'rm -rf "$log"' EXIT INT TERM
passed=0
failed=0
skips=0
tmo=${TEST_TIMEOUT:-300}

# count FILE: add its PASS/FAIL/SKIP lines to the totals and show the
# failures and the skips
count() {
	p=$(grep -ac '^PASS ' "$1")
	f=$(grep -ac '^FAIL ' "$1")
	s=$(grep -ac '^SKIP ' "$1")
	passed=$((passed + p))
	failed=$((failed + f))
	skips=$((skips + s))
	grep -a '^FAIL ' "$1"
	grep -a '^SKIP ' "$1"
	return 0
}

want() { [ -z "$pat" ] || case $1 in *"$pat"*) return 0 ;; *) return 1 ;; esac; }
# skipped NAME: true if the shell test NAME is in $TEST_SKIP
skipped() { case " ${TEST_SKIP:-} " in *" $1 "*) return 0 ;; *) return 1 ;; esac; }

# Shell tests: TEST_JOBS lanes (default 2) each take the next test not yet
# claimed (mkdir is the lock); the results are counted in name order, after
# the unit, golden and bad-input tests.
sh_lane() {
	for t in tests/sh/*.sh; do
		[ -f "$t" ] || continue
		name=${t##*/}
		name=${name%.sh}
		want "$name" || continue
		skipped "$name" && continue
		mkdir "$log/claim-$name" 2>/dev/null || continue
		timeout "$tmo" sh "$t" >"$log/sh-$name.out" 2>"$log/sh-$name.err"
		echo $? >"$log/sh-$name.rc"
	done
}
lanes=${TEST_JOBS:-2}
# start_lanes N: N lanes in the background
start_lanes() {
	i=0
	while [ $i -lt "$1" ]; do
		sh_lane &
		i=$((i + 1))
	done
}
overlap=no
[ "${TEST_OVERLAP:-}" = 1 ] && [ "$lanes" -gt 1 ] && overlap=yes
# alone NAME: true if the unit test NAME runs before the lanes (TEST_ALONE)
alone() { [ $overlap = yes ] && case " ${TEST_ALONE:-} " in *" $1 "*) return 0 ;; *) return 1 ;; esac; }

# unit_test PATH: runs one unit test binary and counts its results
unit_test() {
	t=$1
	name=${t##*/}
	out=$log/$name.out
	timeout "$tmo" "$t" >"$out" 2>"$log/$name.err"
	rc=$?
	count "$out"
	if [ $rc -ne 0 ] && ! grep -aq '^FAIL ' "$out"; then
		echo "FAIL $name: exit status $rc with no failed check"
		tail -n 5 "$log/$name.err"
		failed=$((failed + 1))
	fi
	echo "unit $name: $(grep -ac '^PASS ' "$out") passed, $(grep -ac '^FAIL ' "$out") failed, $(grep -ac '^SKIP ' "$out") skipped" >&2
}
for t in build/tests/test_*; do
	[ -x "$t" ] && want "${t##*/}" && alone "${t##*/}" && unit_test "$t"
done
[ $overlap = yes ] && start_lanes $((lanes - 1))
for t in build/tests/test_*; do
	[ -x "$t" ] && want "${t##*/}" && ! alone "${t##*/}" && unit_test "$t"
done

# Script cases: NAME.bsh run by bladesh, or NAME.sh run by sh with $BLADESH
# naming the binary, in the case's own directory so file names in messages
# are short. Optional NAME.args, NAME.stdin; checked against NAME.out (stdout),
# NAME.err (stderr) and NAME.status (exit status, 0 when absent). Where the
# digits depend on round-off (a diverging run, whose time of crossing a
# bound moves with the BLAS used for the damping's eigenproblem),
# NAME.outpat / NAME.errpat replace NAME.out / NAME.err: one extended
# regular expression per line, which the same line of the output must match
# whole, and as many lines.
#   golden tests    tests/golden/NAME.bsh         (scripts and their output)
#   bad input       tests/bad-input/NAME.{bsh,sh} (each bad input, its error)
# pat_lines PATTERNS FILE: each line of FILE matches the same line of
# PATTERNS (an ERE, whole line), and there are as many; else prints the first
# line that does not
pat_lines() {
	awk 'NR == FNR { p[FNR] = $0; np = FNR; next }
	     { n++; if (n > np || $0 !~ ("^" p[n] "$")) { print "line " n ": " $0; bad = 1; exit } }
	     END { if (!bad && n != np) { print n " lines, want " np; bad = 1 } exit bad }' "$1" "$2"
}
# run_cases DIR PREFIX
run_cases() {
	cd "$top/$1" || exit 1
	for s in *.bsh *.sh; do
		[ -f "$s" ] || continue
		name=${s%.*}
		want "$2-$name" || continue
		args=""
		[ -f "$name.args" ] && args=$(cat "$name.args")
		if [ -f "$name.stdin" ]; then in=$name.stdin; else in=/dev/null; fi
		case $s in
		*.sh) BLADESH=$top/bladesh timeout "$tmo" sh "$s" <"$in" >"$log/g.out" 2>"$log/g.err" ;;
		# shellcheck disable=SC2086
		*) timeout "$tmo" "$top/bladesh" "$s" $args <"$in" >"$log/g.out" 2>"$log/g.err" ;;
		esac
		rc=$?
		want_rc=0
		[ -f "$name.status" ] && want_rc=$(cat "$name.status")
		why=""
		[ "$rc" = "$want_rc" ] || why="exit status $rc, want $want_rc"
		if [ -f "$name.out" ] && ! cmp -s "$log/g.out" "$name.out"; then
			why="$why${why:+; }stdout differs: $(diff "$name.out" "$log/g.out" | head -n 6 | tr '\n' '|')"
		fi
		if [ -f "$name.err" ] && ! cmp -s "$log/g.err" "$name.err"; then
			why="$why${why:+; }stderr differs: $(diff "$name.err" "$log/g.err" | head -n 6 | tr '\n' '|')"
		fi
		for p in out err; do
			[ -f "$name.${p}pat" ] || continue
			bad=$(pat_lines "$name.${p}pat" "$log/g.$p") || why="$why${why:+; }std$p does not match $name.${p}pat: $bad"
		done
		if [ -z "$why" ]; then
			passed=$((passed + 1))
		else
			echo "FAIL $2-$name: $why"
			failed=$((failed + 1))
		fi
	done
	echo "$2: done" >&2
	cd "$top" || exit 1
}
run_cases tests/golden golden
[ -d tests/bad-input ] && run_cases tests/bad-input bad

# the shell tests: all lanes now, or (TEST_OVERLAP) the last one here
if [ $overlap = yes ]; then
	sh_lane
else
	start_lanes "$lanes"
fi
wait
for t in tests/sh/*.sh; do
	[ -f "$t" ] || continue
	name=${t##*/}
	name=${name%.sh}
	want "$name" || continue
	if skipped "$name"; then
		echo "sh $name: skipped (TEST_SKIP)" >&2
		continue
	fi
	out=$log/sh-$name.out
	rc=$(cat "$log/sh-$name.rc" 2>/dev/null || echo 127)
	count "$out"
	if [ "$rc" -ne 0 ] && ! grep -aq '^FAIL ' "$out"; then
		echo "FAIL $name: exit status $rc with no failed check"
		tail -n 5 "$log/sh-$name.err"
		failed=$((failed + 1))
	fi
	echo "sh $name: $(grep -ac '^PASS ' "$out") passed, $(grep -ac '^FAIL ' "$out") failed, $(grep -ac '^SKIP ' "$out") skipped" >&2
done

echo "$passed passed, $failed failed, $skips skipped"
[ "$failed" -eq 0 ]
