#!/bin/sh
# tests/sh/hb.sh: the steady-state commands hbm and frc. hbm's peak |v2| on
# the couple at task-1 conditions against long time integrations (run, to
# steady state: the decay time is about 0.24 s) at 5 frequencies, within
# 0.5 %; the kept run; the stability line; frc's table; bad input.
bin=$(pwd)/bladesh
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bladesh-hb.XXXXXX") || { echo "FAIL hb-tmpdir"; exit 1; }
trap 'rm -rf "$tmp"' EXIT
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1: $2"; }
model='reference blades=2; speed rpm=263.3; friction law=paper d=2'

# hbm against run at 5 frequencies: the largest relative difference
"$bin" -c "$model
set worst 0
foreach f {120 124 131.65 140 145} {
	excite harmonic amplitude=15 frequency=\$f
	run name=r duration=2.5 dt=2e-5 record={v2} quiet=yes rtol=1e-8 atol=1e-12
	set pr [stat peak signal=v2 run=r from=2.4]
	hbm name=s record={v2} stability=no quiet=yes
	set ph [stat peak signal=v2 run=s]
	set d [expr {abs(\$ph - \$pr) / \$pr}]
	puts \"\$f \$pr \$ph \$d\"
	if {\$d > \$worst} { set worst \$d }
}
puts \"worst \$worst\"" >"$tmp/cmp" 2>"$tmp/err"
w=$(awk '/^worst/ { print $2 }' "$tmp/cmp")
if [ -n "$w" ] && awk -v w="$w" 'BEGIN { exit !(w <= 0.005) }'; then
	pass hb-hbm-vs-run-5-frequencies
else
	fail hb-hbm-vs-run-5-frequencies "worst $w: $(tr '\n' '|' <"$tmp/cmp") $(head -c 300 "$tmp/err")"
fi

# the kept run: one period of 513 samples; stat takes it; the statistics line
"$bin" -c "$model; excite harmonic amplitude=15 frequency=131.65
hbm name=s record={v2 slipA1} reduce=2 harmonics=5
puts [stat peak signal=v2 run=s]
table run=s out=$tmp/s.txt" >"$tmp/out" 2>"$tmp/err"
rows=$(grep -vc '^#' "$tmp/s.txt" 2>/dev/null)
if [ "$rows" = 513 ] && head -1 "$tmp/s.txt" | grep -q '^# t/s v2/m slipA1/(m/s)'; then
	pass hb-hbm-run-one-period
else
	fail hb-hbm-run-one-period "$rows rows: $(head -1 "$tmp/s.txt")"
fi
if grep -q '^hbm s: f = 131.65 Hz, 5 harmonics, 1024 samples, .* newton iterations, residual .*, floquet max .* (stable)' "$tmp/err"; then
	pass hb-hbm-statistics-and-stability
else
	fail hb-hbm-statistics-and-stability "$(head -c 300 "$tmp/err")"
fi

# frc without friction: a table of at least 20 points with a stable column
"$bin" -c "reference blades=2; speed rpm=263.3; friction law=none; excite harmonic amplitude=15 frequency=131.65
frc from=120 to=145 record={v2} harmonics=1 samples=16 quiet=yes out=-" >"$tmp/frc" 2>"$tmp/err"
n=$(grep -vc '^#' "$tmp/frc")
if head -1 "$tmp/frc" | grep -q '^# f/Hz v2_amp/m stable floquet_max$' && [ "$n" -ge 20 ] &&
	awk '!/^#/ && ($3 != 1 || $4 > 1) { bad = 1 } END { exit bad }' "$tmp/frc"; then
	pass hb-frc-table
else
	fail hb-frc-table "$n points: $(head -3 "$tmp/frc" | tr '\n' '|') $(head -c 200 "$tmp/err")"
fi
if awk '!/^#/ { if (NR > 2 && $1 <= f) bad = 1; f = $1 } END { exit bad || f != 145 }' "$tmp/frc"; then
	pass hb-frc-ends-at-to
else
	fail hb-frc-ends-at-to "$(tail -2 "$tmp/frc" | tr '\n' '|')"
fi

# frc on the couple with law (31), d = 2, at task-1 conditions: the curve
# covers 120 ... 145 Hz (through the peak near 132.3 Hz and the corners past
# it) with >= 20 points, and its last point is hbm's own solution at 145 Hz
"$bin" -c "reference blades=2; speed rpm=263.3; friction law=paper d=2; excite harmonic amplitude=15 frequency=145
frc from=120 to=145 record={v2} stability=no quiet=yes out=-
hbm name=s record={v2} stability=no quiet=yes; puts \"# hbm [stat peak signal=v2 run=s]\"" >"$tmp/frc" 2>"$tmp/err"
n=$(grep -vc '^#' "$tmp/frc")
if awk '/^# hbm/ { h = $3 } !/^#/ { if (first == "") first = $1; last = $1; a = $2; if ($2 > pk) { pk = $2; fp = $1 } }
	END { exit !(first == 120 && last == 145 && fp > 132 && fp < 133 && h > 0 && (a - h) / h < 1e-4 && (h - a) / h < 1e-4) }' \
	"$tmp/frc" && [ "$n" -ge 20 ]; then
	pass hb-frc-couple-law31
else
	fail hb-frc-couple-law31 "$n points: $(head -2 "$tmp/frc" | tr '\n' '|') ... $(tail -2 "$tmp/frc" | tr '\n' '|') $(head -c 300 "$tmp/err")"
fi

# bad input
"$bin" -c "$model; excite harmonic amplitude=15 frequency=131.65; hbm harmonics=5 samples=10" >/dev/null 2>"$tmp/err"
grep -q 'at least 2H+1 = 11' "$tmp/err" && pass hb-aliasing-refused || fail hb-aliasing-refused "$(head -c 200 "$tmp/err")"
"$bin" -c "$model; excite pulses amplitude=15 period=0.01 width=0.001; hbm" >/dev/null 2>"$tmp/err"
grep -q 'pulse train' "$tmp/err" && pass hb-pulses-refused || fail hb-pulses-refused "$(head -c 200 "$tmp/err")"
"$bin" -c "$model; hbm" >/dev/null 2>"$tmp/err"
grep -q 'no excitation' "$tmp/err" && pass hb-no-excitation-refused || fail hb-no-excitation-refused "$(head -c 200 "$tmp/err")"
"$bin" -c "$model; excite harmonic amplitude=15 frequency=131.65; hbm record={v2 ekin}" >/dev/null 2>"$tmp/err"
grep -q "energies are not recorded" "$tmp/err" && pass hb-energy-refused || fail hb-energy-refused "$(head -c 200 "$tmp/err")"
"$bin" -c "reference blades=60 ring=yes elements=20; excite harmonic amplitude=15 frequency=131.65; hbm harmonics=200 sector=no" >/dev/null 2>"$tmp/err"
grep -q 'GB' "$tmp/err" && pass hb-too-large-refused || fail hb-too-large-refused "$(head -c 200 "$tmp/err")"
# run init=NAME continues an hbm solution in time: a periodic state stays
# periodic, so a 0.1 s run from it (14 periods at 140 Hz) has hbm's peak,
# by time integration (within 0.5 %, the issue's HB-against-time bound);
# with reduce= the state is the reduced system's, and a full run refuses it.
"$bin" -c "$model; excite harmonic amplitude=15 frequency=140; hbm name=s quiet=yes stability=no; puts \"hbm_peak: [stat peak signal=v2 run=s]\"; run name=c init=s duration=0.1 record={v2} quiet=yes; puts \"run_peak: [stat peak signal=v2 run=c]\"" >"$tmp/init" 2>"$tmp/err"
a=$(awk '$1 == "hbm_peak:" { print $2 }' "$tmp/init")
b=$(awk '$1 == "run_peak:" { print $2 }' "$tmp/init")
if [ -n "$a" ] && [ -n "$b" ] && awk -v a="$a" -v b="$b" 'BEGIN { exit !((a - b)^2 < (0.005 * a)^2 && b > 0) }'; then
	pass hb-run-init-continues
else
	fail hb-run-init-continues "hbm $a, run $b; $(head -c 300 "$tmp/err")"
fi
"$bin" -c "$model; excite harmonic amplitude=15 frequency=140; hbm name=s quiet=yes stability=no reduce=4; run init=s duration=0.01 quiet=yes" >/dev/null 2>"$tmp/err"
grep -q 'reduce= differs' "$tmp/err" && pass hb-run-init-reduced-refused || fail hb-run-init-reduced-refused "$(head -c 200 "$tmp/err")"

# a heavy normal load (pull 20 N, the couple stuck in the micro-slip branch):
# neither the linear start nor the homotopy reaches it, Newton from zero slip
# does; its peak against a run of 1 s (to 1e-4 of steady), and the
# convergence check quiet (no change from 7 to 9 harmonics)
"$bin" -c "$model; excite harmonic amplitude=15 frequency=131.65; friction-element pull=20
hbm name=s record={v2} stability=no
run name=r duration=1 rtol=1e-8 atol=1e-13 record={v2} quiet=yes
puts \"[stat peak signal=v2 run=s] [stat peak signal=v2 run=r last=0.0076]\"" >"$tmp/out" 2>"$tmp/err"
if awk '{ exit !(NF == 2 && ($1 - $2)^2 < (2e-4 * $2)^2) }' "$tmp/out" && ! grep -q warning "$tmp/err" &&
	grep -q 'peaks 0 % from 7 harmonics' "$tmp/err"; then
	pass hb-stuck-start
else
	fail hb-stuck-start "$(cat "$tmp/out") $(head -c 400 "$tmp/err")"
fi

# partly stuck (pull 10 N): the 9-harmonic balance is 10 % below the time
# integration (7.53e-6 m); the check says the peaks still move with H
"$bin" -c "$model; excite harmonic amplitude=15 frequency=131.65; friction-element pull=10
hbm name=s record={v2} stability=no quiet=yes" >"$tmp/out" 2>"$tmp/err"
if grep -q '^warning: hbm: the peaks change by [0-9.]* % from 7 to 9 harmonics: the balance has not converged' "$tmp/err"; then
	pass hb-convergence-warning
else
	fail hb-convergence-warning "$(head -c 400 "$tmp/err")"
fi
exit 0
