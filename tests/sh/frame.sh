#!/bin/sh
# tests/sh/frame.sh: lumped oscillators, ground contacts and base excitation
# in the shell (issue 14): excite base + hbm against the closed-form
# transmissibility; the measured friction frame (tests/data/friction-frame)
# built from its README's values and run against its record (the NMSE is
# printed, not asserted: nothing here is fitted); bad input.
bin=$(pwd)/bladesh
data=$(pwd)/tests/data/friction-frame
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bladesh-frame.XXXXXX") || { echo "FAIL frame-tmpdir"; exit 1; }
trap 'rm -rf "$tmp"' EXIT
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1: $2"; }

# harmonic base motion, hbm: |z| = U sqrt(k^2 + (c w)^2) / sqrt((k - m w^2)^2 + (c w)^2)
"$bin" -c 'lumped osc mass=2 stiffness=800 damping=0.8; row blades=osc count=1
excite base amplitude=0.01 frequency=2
hbm name=s record={v1 base1} harmonics=3 quiet=yes
set w [expr {2 * 3.141592653589793 * 2}]
set want [expr {0.01 * sqrt(800.0 ** 2 + (0.8 * $w) ** 2) / sqrt((800 - 2 * $w * $w) ** 2 + (0.8 * $w) ** 2)}]
puts "got [stat peak signal=v1 run=s] want $want base [stat peak signal=base1 run=s]"' >"$tmp/out" 2>"$tmp/err"
if awk '/^got/ { d = ($2 - $4) / $4; if (d < 0) d = -d; ok = d < 1e-4 && $6 > 0.00999 && $6 <= 0.01 } END { exit !ok }' "$tmp/out"; then
	pass frame-hbm-base-transmissibility
else
	fail frame-hbm-base-transmissibility "$(cat "$tmp/out") $(head -c 300 "$tmp/err")"
fi

# the signals of an oscillator with a ground contact and a base motion
"$bin" -c 'lumped osc mass=1 stiffness=100; row blades=osc count=1; ground normal=1 law=coulomb f=0.2
excite base amplitude=0.01 frequency=1; signals' >"$tmp/out" 2>"$tmp/err"
if grep -q '^slipG1 m/s' "$tmp/out" && grep -q '^ftG1 N' "$tmp/out" && grep -q '^base1 m' "$tmp/out" &&
	! grep -q '^psi1' "$tmp/out"; then
	pass frame-signals
else
	fail frame-signals "$(tr '\n' '|' <"$tmp/out") $(head -c 300 "$tmp/err")"
fi

# the frame of the README on the 250 g record: Coulomb friction N mu =
# 0.083 N (Den Hartog's continuous-motion amplitude 1.68 mm of the record
# at beta = 0.32, by hand), base from the record's u, 10 s from rest
"$bin" -c "record r250 file=$data/frame-250g.dat map={x v1}
lumped frame mass=3.0799 stiffness=1191 damping=0.669; row blades=frame count=1; damping none
ground blade=1 normal=1 law=coulomb f=0.083 eps=1e-4
excite base record=r250 column=u
run name=sim duration=10 dt=0.004 record={v1 base1 ftG1 balance work} quiet=yes out=$tmp/sim.txt
puts \"balance [stat peak signal=balance] work [stat max signal=work]\"" >"$tmp/out" 2>"$tmp/err"
st=$?
grep -v '^#' "$data/frame-250g.dat" >"$tmp/rec"
grep -v '^#' "$tmp/sim.txt" >"$tmp/sim" 2>/dev/null
nmse=$(paste "$tmp/rec" "$tmp/sim" | awk '$1 >= 1 { n++; x[n] = $2; s[n] = $5; mx += $2; ms += $5 }
	END { if (n < 100) exit; mx /= n; ms /= n; off = mx - ms
	for (i = 1; i <= n; i++) { e += (x[i] - s[i] - off) ^ 2; v += (x[i] - mx) ^ 2 }
	printf "%.4g %.4g\n", 100 * e / v, off }')
echo "# frame 250 g, Coulomb 0.083 N, from rest: nmse_percent offset_m = $nmse" >&2
drive=$(sed -n 's/^excite base: record r250 column u: drive \([0-9.e+-]*\) Hz.*/\1/p' "$tmp/err")
if [ $st = 0 ] && [ "$(wc -l <"$tmp/sim")" = 2501 ] && awk -v n="${nmse%% *}" -v f="$drive" \
	'BEGIN { exit !(n == n + 0 && n >= 0 && n < 1e6 && f > 0.9 && f < 1.1) }' &&
	awk '/^balance/ { exit !($2 < 1e-3 * $4) }' "$tmp/out"; then
	pass "frame-250g-smoke (nmse ${nmse%% *} %)"
else
	fail frame-250g-smoke "status $st nmse '$nmse' drive '$drive': $(cat "$tmp/out") $(head -c 400 "$tmp/err")"
fi

# bad input: each must fail with the words given
printf '# t/s u/m\n0 0\n0.1 1\n0.2 0\n0.3 -1\n0.4 0\n0.5 1\n0.6 0\n0.7 -1\n0.8 0\n' >"$tmp/short.dat"
bad() { # NAME WORDS SCRIPT
	"$bin" -c "$3" >"$tmp/bo" 2>"$tmp/be"
	if [ $? != 0 ] && grep -q -- "$2" "$tmp/be"; then pass "frame-bad-$1"; else fail "frame-bad-$1" "$(head -c 300 "$tmp/be")"; fi
}
bad negative-mass 'mass m = -3 kg: must be > 0' 'lumped a mass=-3 stiffness=10'
bad base-on-beams 'blade 1 is a beam blade' 'reference; excite base amplitude=0.01 frequency=1'
bad missing-column "no column 'w': the header names t x u" "record r file=$data/frame-250g.dat map={x v1}
lumped a mass=1 stiffness=10; row blades=a count=1; excite base record=r column=w"
bad short-record 'too short a record' "record r file=$tmp/short.dat map={u v1}
lumped a mass=1 stiffness=10; row blades=a count=1; excite base record=r column=u"
bad ground-no-normal 'give its normal load normal=N' 'lumped a mass=1 stiffness=10; row blades=a count=1; ground law=coulomb'
bad ground-arm 'arm must be 0' 'lumped a mass=1 stiffness=10; row blades=a count=1; ground normal=1 arm=0.01'
bad psi-of-oscillator 'lumped oscillator: it has v and vdot only' 'lumped a mass=1 stiffness=10; row blades=a count=1
excite harmonic amplitude=1 frequency=1; run duration=0.01 record={psi1}'
bad reduce-oscillator 'lumped oscillator' 'lumped a mass=1 stiffness=10; row blades=a count=1
excite harmonic amplitude=1 frequency=1; run duration=0.01 reduce=1'
bad base-keys "does not belong to 'excite base" 'lumped a mass=1 stiffness=10; row blades=a count=1
excite base amplitude=0.01 frequency=1 period=2'
bad frc-base "frc: a base excitation's force k u + c u' changes with the frequency, and frc does not follow that" 'lumped a mass=1 stiffness=10; row blades=a count=1
excite base amplitude=0.01 frequency=1; frc from=0.5 to=1.5'
