#!/bin/sh
# tests/sh/runinit.sh: the time-domain companions of the steady state.
# run init=RUN: a run of 0.2 s continued by another of 0.2 s ends at the
# state of one run of 0.4 s (within the integration tolerance), its t
# column goes on from 0.2, and a pulse train goes on in phase. run
# steady=TOL: a linear blade (no friction element, 2 % damping) under a
# harmonic force stops at the steady peak of the frequency-domain solution
# (hbm with one harmonic: the direct solve of (K - W^2 M + i W C) Q = F)
# and of a long run's last period. Bad input.
bin=$(pwd)/bladesh
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bladesh-runinit.XXXXXX") || { echo "FAIL runinit-tmpdir"; exit 1; }
trap 'rm -rf "$tmp"' EXIT
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1: $2"; }
couple='reference blades=2; speed rpm=263.3; friction law=paper d=2'
tol='rtol=1e-8 atol=1e-12 quiet=yes record={v2 ve1}'

# continuity: a, then b from a, against c over the whole span; $1 the
# excitation, $2 the test's name
continuity() {
	"$bin" -c "$couple; $1
run name=a duration=0.2 $tol
run name=b init=a duration=0.2 $tol
run name=c duration=0.4 $tol
table run=b out=$tmp/b.txt
table run=c out=$tmp/c.txt" >"$tmp/out" 2>"$tmp/err"
	t0=$(awk '!/^#/ { print $1; exit }' "$tmp/b.txt" 2>/dev/null)
	d=$(tail -1 "$tmp/b.txt" | awk -v c="$(tail -1 "$tmp/c.txt")" '{ split(c, x, " ");
		d = 0; for (i = 2; i <= NF; i++) { e = $i - x[i]; e = e < 0 ? -e : e; s = x[i] < 0 ? -x[i] : x[i];
		if (e / (s + 1e-9) > d) d = e / (s + 1e-9) } print (x[1] == $1 ? d : "t" $1 "/" x[1]) }')
	if [ "$t0" = 0.2 ] && [ -n "$d" ] && awk -v d="$d" 'BEGIN { exit !(d + 0 == d && d < 1e-4) }'; then
		pass "$2"
	else
		fail "$2" "b starts at $t0, last rows differ by $d; $(head -c 300 "$tmp/err")"
	fi
}
continuity 'excite harmonic amplitude=15 frequency=131.65' runinit-continues-harmonic
# the pulses (period 5 ms) are on at t = 0.2 s: b starts within one
continuity 'excite pulses amplitude=15 period=0.005 width=0.002 delay=0' runinit-continues-pulses

# reduce=: the reduced state continues with the same reduce=, not another
"$bin" -c "$couple; excite harmonic amplitude=15 frequency=131.65
run name=a duration=0.05 reduce=2 quiet=yes
run name=b init=a duration=0.05 reduce=2 quiet=yes
puts [stat max signal=v2 run=b]
run name=c init=a duration=0.05 quiet=yes" >"$tmp/out" 2>"$tmp/err"
if grep -q '^-c:5:1: run init=a: a has [0-9]* states, this model has [0-9]* (another model, or reduce= differs?)' "$tmp/err" &&
	[ "$(grep -c . "$tmp/out")" = 1 ]; then
	pass runinit-reduced-size-checked
else
	fail runinit-reduced-size-checked "$(head -c 300 "$tmp/err")"
fi

# steady: a linear blade at 125 Hz against the frequency domain and a long run
"$bin" -c "reference blades=1; speed rpm=263.3; damping ratio=0.02; excite harmonic amplitude=15 frequency=125
run name=s steady=1e-7 record={v1} rtol=1e-10 atol=1e-14 dt=1e-5 quiet=no
hbm name=h record={v1} harmonics=1 quiet=yes
puts \"hbm [stat peak signal=v1 run=h]\"
run name=l duration=2 record={v1} rtol=1e-10 atol=1e-14 dt=1e-5 quiet=yes
puts \"long [stat peak signal=v1 run=l from=1.9]\"
table run=s out=$tmp/s.txt" >"$tmp/out" 2>"$tmp/err"
te=$(sed -n 's/^run s: steady after [0-9]* periods of 0.008 s (t = \([0-9.]*\) s): the peak of v1 changed by .* % in the last period (steady=1e-07)$/\1/p' "$tmp/err")
ps=$(awk -v te="$te" '!/^#/ && $1 >= te - 0.008 { a = $2 < 0 ? -$2 : $2; if (a > m) m = a } END { print m }' "$tmp/s.txt" 2>/dev/null)
ph=$(awk '/^hbm/ { print $2 }' "$tmp/out")
pl=$(awk '/^long/ { print $2 }' "$tmp/out")
if [ -n "$te" ] && [ -n "$ps" ] && [ -n "$ph" ] && [ -n "$pl" ] && awk -v s="$ps" -v h="$ph" -v l="$pl" -v te="$te" \
	'function ab(x) { return x < 0 ? -x : x } BEGIN { exit !(te < 1.5 && ab(s - h) < 1e-4 * h && ab(s - l) < 1e-6 * l) }'; then
	pass runinit-steady-linear-peak
else
	fail runinit-steady-linear-peak "t $te, peak $ps, hbm $ph, long $pl; $(head -c 300 "$tmp/err")"
fi

# not steady within duration=: an error naming the change, the samples kept
"$bin" -c "$couple; excite harmonic amplitude=15 frequency=131.65
catch { run name=s steady=1e-6 duration=0.1 record={v2} quiet=yes } msg
puts \$msg
puts [stat max signal=v2 run=s]" >"$tmp/out" 2>"$tmp/err"
if grep -q '^run s: not steady after 0.1 s (13 periods): the peak of v2 still changed by .* % per period (steady=1e-06); the 1001 samples are kept$' "$tmp/out" &&
	[ "$(grep -c . "$tmp/out")" = 2 ]; then
	pass runinit-not-steady
else
	fail runinit-not-steady "$(head -c 300 "$tmp/out") $(head -c 300 "$tmp/err")"
fi

# bad input: each refused with its message
bad() {
	"$bin" -c "$couple; excite harmonic amplitude=15 frequency=131.65; run name=a duration=0.01 quiet=yes; $1" >"$tmp/out" 2>"$tmp/err"
	if [ $? -ne 0 ] && grep -q -- "$2" "$tmp/err"; then pass "$3"; else fail "$3" "$(head -c 300 "$tmp/err")"; fi
}
bad 'run init=nosuch duration=0.01' "key 'init': no run named 'nosuch'" runinit-bad-unknown
bad 'reference blades=3; run init=a duration=0.01' 'run init=a: a has 62 states, this model has 94' runinit-bad-size
bad 'run steady=0' "key 'steady': got 0; must lie in (0, 1)" runinit-bad-steady-zero
bad 'run steady=-1e-3' "key 'steady': got -0.001" runinit-bad-steady-negative
bad 'excite none; run steady=1e-3' "key 'steady': the excitation has no period (not harmonic or pulses); give the period with period=S" runinit-bad-no-period
bad 'run period=0.01' "key 'period': only goes with steady=" runinit-bad-period-alone
bad 'run steady=1e-3 period=-1' "key 'period': got -1; must be > 0" runinit-bad-period
bad 'run steady=1e-3 dt=0.002' "key 'steady': dt = 0.002 s gives fewer than 10 samples a period" runinit-bad-coarse-dt

# steady=1e-5, the help's recommendation, stops on the couple at 140 Hz (the
# sampling phase's jitter of the peak estimate once kept it going to the
# 10 s limit) and its last period's peak is that of a run 4 s long (where
# the transient has decayed below 1e-6) within 2e-5
"$bin" -c "$couple; excite harmonic amplitude=15 frequency=140
run name=s steady=1e-5 record={v2} quiet=yes
puts [stat peak signal=v2 run=s last=[expr {1.0/140}]]
run name=l duration=4 record={v2} quiet=yes
puts [stat peak signal=v2 run=l from=3.99]" >"$tmp/out" 2>"$tmp/err"
ps=$(sed -n 1p "$tmp/out"); pl=$(sed -n 2p "$tmp/out")
if [ -n "$pl" ] && awk -v a="$ps" -v b="$pl" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 2e-5 * b) }'; then
	pass runinit-steady-140hz
else
	fail runinit-steady-140hz "steady $ps, long $pl; $(head -c 300 "$tmp/err")"
fi

# stat last=S is the window [t_end - S, t_end]; with from= it is refused
"$bin" -c "$couple; excite harmonic amplitude=15 frequency=140; run name=a duration=0.05 quiet=yes
puts [expr {[stat peak signal=v2 last=0.01] == [stat peak signal=v2 from=0.04]}]
puts [expr {[stat max signal=v2 last=0] == [stat max signal=v2 from=0.05]}]" >"$tmp/out" 2>"$tmp/err"
if [ "$(tr '\n' ' ' <"$tmp/out")" = "1 1 " ]; then pass runinit-stat-last; else fail runinit-stat-last "$(cat "$tmp/out") $(head -c 300 "$tmp/err")"; fi
bad 'stat peak signal=v2 last=0.001 from=0' "key 'last': last= goes without from= and to=" runinit-bad-last-from
bad 'stat peak signal=v2 last=-1' "key 'last': got -1; must be a duration >= 0, s" runinit-bad-last-negative
