#!/bin/sh
# tests/valgrind.sh: a representative subset under valgrind's memcheck
# (make check-valgrind): no memory errors, and no leaks at exit.
# Prints PASS/FAIL lines and ends with "N passed, N failed".
command -v valgrind >/dev/null 2>&1 || { echo "valgrind is not installed (Debian package valgrind)"; echo "0 passed, 1 failed"; exit 1; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bladesh-vg.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
passed=0
failed=0
# vg NAME ARGS...: runs ./bladesh ARGS under memcheck
vg() {
	name=$1
	shift
	valgrind -q --error-exitcode=99 --leak-check=full --show-leak-kinds=definite,indirect \
		--errors-for-leak-kinds=definite,indirect ./bladesh "$@" >"$tmp/out" 2>"$tmp/err" </dev/null
	rc=$?
	if [ $rc = 99 ] || grep -q '^==[0-9]*==' "$tmp/err"; then
		echo "FAIL valgrind-$name: $(grep '^==' "$tmp/err" | head -n 5 | tr '\n' '|')"
		failed=$((failed + 1))
	else
		echo "PASS valgrind-$name"
		passed=$((passed + 1))
	fi
}
vg help -c 'help; help run'
vg language -c 'proc f {n} {if {$n < 2} {return 1}; expr {$n * [f [expr {$n - 1}]]}}; puts [f 10]; foreach x [range 0 1 0.25] {lappend l $x}; puts [lsort -real -decreasing $l]; catch {error boom} m; puts $m'
vg error-report -c 'proc g {} {nosuch}; g'
vg reference-blade scripts/reference-blade.bsh
vg task1-short -c 'reference; speed rpm=263.3; excite harmonic amplitude=15 frequency=131.65
run name=a duration=0.02 record={v2 slipB1 force2 ekin balance}; stats signal=v2; table from=0.019
run name=b duration=0.02 method=bs23 record={v2 v2_3} reduce=4 quiet=yes; runs; campbell rpm={0 300} count=2'
vg pulses-table -c "reference; excite pulses amplitude=15 period=0.0076 width=0.00566 off=0.01; run duration=0.012 quiet=yes out=$tmp/p.dat; modes count=3 scope=blade shapes=$tmp/s.dat out=none"
vg bad-input -c 'reference; friction law=paper fs=0.1 fd=0.3'
vg extension -c 'reference; extension detuning-mass dm=0.002; extension quadratic-damping cq=1; run duration=0.01 quiet=yes; extension none'
echo "$passed passed, $failed failed"
[ $failed = 0 ]
