#!/bin/sh
# tests/sh/curve.sh: an frc curve kept as a result: table, stat and plot
# treat its first column as the frequency (f/Hz, "f (Hz)"), not as a time;
# a curve and a run cannot share an x axis. The linear couple at 1 harmonic
# keeps it quick; its peak against hbm solved at the curve's top frequency.
bin=$(pwd)/bladesh
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bladesh-curve.XXXXXX") || { echo "FAIL curve-tmpdir"; exit 1; }
trap 'rm -rf "$tmp"' EXIT
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1: $2"; }
lin='reference blades=2; speed rpm=263.3; friction law=none; excite harmonic amplitude=15 frequency=131.65'

"$bin" -c "$lin
frc name=c from=125 to=140 record={v2} harmonics=1 samples=16 quiet=yes
table run=c from=130 to=131 out=$tmp/t.dat
puts \"peak [stat peak signal=v2_amp run=c]\"
puts \"fpeak [stat tpeak signal=v2_amp run=c]\"
plot run=c signals=v2_amp script=$tmp/c.gp png=$tmp/c.png" >"$tmp/out" 2>"$tmp/err"
if head -1 "$tmp/t.dat" | grep -q '^# f/Hz v2_amp/m stable/1 floquet_max/1 point/1$' &&
	awk '!/^#/ && ($1 < 130 || $1 > 131) { bad = 1 } !/^#/ { n++ } END { exit bad || n < 1 }' "$tmp/t.dat"; then
	pass curve-table-header-f
else
	fail curve-table-header-f "$(head -3 "$tmp/t.dat" | tr '\n' '|') $(head -c 300 "$tmp/err")"
fi
if grep -q '^set xlabel "f (Hz)"$' "$tmp/c.gp" && grep -q noenhanced "$tmp/c.gp"; then
	pass curve-plot-xlabel
else
	fail curve-plot-xlabel "$(grep xlabel "$tmp/c.gp")"
fi

# the curve's peak and its frequency against hbm at that frequency
fp=$(awk '$1 == "fpeak" { print $2 }' "$tmp/out"); pk=$(awk '$1 == "peak" { print $2 }' "$tmp/out")
"$bin" -c "$lin; excite harmonic amplitude=15 frequency=$fp; hbm name=s record={v2} harmonics=1 samples=16 quiet=yes
puts [stat peak signal=v2 run=s]" >"$tmp/h" 2>"$tmp/err"
ph=$(cat "$tmp/h")
if [ -n "$pk" ] && awk -v a="$pk" -v b="$ph" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d < 1e-6 * b) }'; then
	pass curve-stat-peak-is-hbm
else
	fail curve-stat-peak-is-hbm "curve $pk at $fp Hz, hbm $ph; $(head -c 300 "$tmp/err")"
fi

# a curve and a time run cannot share an x axis
"$bin" -c "$lin
frc name=c from=125 to=126 record={v2} harmonics=1 samples=16 quiet=yes
run name=r duration=0.01 record={v2} quiet=yes
plot run={c r} signals=v2" >"$tmp/out" 2>"$tmp/err"
if [ $? -ne 0 ] && grep -q "key 'run': runs c and r have different first columns (f, t): they cannot share an x axis" "$tmp/err"; then
	pass curve-plot-mixed-refused
else
	fail curve-plot-mixed-refused "$(head -c 300 "$tmp/err")"
fi
