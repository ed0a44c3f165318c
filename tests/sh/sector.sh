#!/bin/sh
# tests/sh/sector.sh: hbm and frc on one sector of a tuned ring (cyclic
# symmetry) against the whole ring (sector=no) and against a time
# integration of the whole ring to steady state; the stderr note; the
# refusals of sector=yes.
bin=$(pwd)/bladesh
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bladesh-sector.XXXXXX") || { echo "FAIL sector-tmpdir"; exit 1; }
trap 'rm -rf "$tmp"' EXIT
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1: $2"; }
ring='reference blades=4 ring=yes; speed rpm=263.3; friction law=paper d=2; excite harmonic amplitude=15 frequency=131.65'

# hbm: the sector's peaks of blades 2 and 4 and of a contact of element 4
# (blade 4 to blade 1) equal the whole ring's
"$bin" -c "$ring
hbm name=s record={v2 v4 slipB4} stability=no
puts \"s [stat peak signal=v2 run=s] [stat peak signal=v4 run=s] [stat peak signal=slipB4 run=s]\"
hbm name=w record={v2 v4 slipB4} stability=no sector=no
puts \"w [stat peak signal=v2 run=w] [stat peak signal=v4 run=w] [stat peak signal=slipB4 run=w]\"" >"$tmp/out" 2>"$tmp/err"
if awk '/^s / { for (i = 2; i <= 4; i++) s[i] = $i } /^w / { for (i = 2; i <= 4; i++) w[i] = $i }
	END { if (!(2 in s) || !(2 in w)) exit 1
	      for (i = 2; i <= 4; i++) { d = s[i] - w[i]; if (d < 0) d = -d; if (!(w[i] > 0) || d > 1e-8 * w[i]) exit 1 } }' "$tmp/out"; then
	pass sector-hbm-equals-whole-ring
else
	fail sector-hbm-equals-whole-ring "$(tr '\n' '|' <"$tmp/out") $(head -c 300 "$tmp/err")"
fi
if [ "$(grep -c '^sector: 1 of 4 blades, engine order 2$' "$tmp/err")" = 1 ] &&
	grep -q '^hbm s: .* (3 contact dofs)' "$tmp/err" && grep -q '^hbm w: .* (12 contact dofs)' "$tmp/err"; then
	pass sector-hbm-says-so
else
	fail sector-hbm-says-so "$(head -c 400 "$tmp/err")"
fi

# the sector's peak of v2 against the whole ring run until steady. The
# ring needs more harmonics than the couple: 9 give 1.3 % less than the
# run, 25 0.4 %, 40 0.28 %, 60 0.19 % (cheap on the sector: 0.2 s at 40)
"$bin" -c "$ring
hbm name=s record={v2} stability=no quiet=yes harmonics=40 samples=16384
puts \"hbm [stat peak signal=v2 run=s]\"
run name=r steady=1e-6 duration=4 dt=2e-5 record={v2} rtol=1e-8 atol=1e-12 quiet=no
table run=r out=$tmp/r.txt" >"$tmp/out" 2>"$tmp/err"
te=$(sed -n 's/^run r: steady after [0-9]* periods of [0-9.]* s (t = \([0-9.]*\) s).*/\1/p' "$tmp/err")
pr=$(awk -v te="$te" '!/^#/ && $1 >= te - 1 / 131.65 { a = $2 < 0 ? -$2 : $2; if (a > m) m = a } END { print m }' "$tmp/r.txt" 2>/dev/null)
ph=$(awk '/^hbm/ { print $2 }' "$tmp/out")
if [ -n "$te" ] && [ -n "$pr" ] && [ -n "$ph" ] &&
	awk -v r="$pr" -v h="$ph" 'BEGIN { d = (h - r) / r; if (d < 0) d = -d; exit !(d <= 0.005) }'; then
	pass sector-hbm-vs-run-steady
else
	fail sector-hbm-vs-run-steady "hbm $ph, run $pr (steady at $te s); $(head -c 300 "$tmp/err")"
fi

# frc at the fixed engine order: the sector's curve against the whole ring's
# at the frequencies both have (the same continuation, rounded differently)
"$bin" -c "$ring
frc from=126 to=138 harmonics=3 samples=128 tol=1e-9 record={v2 v3} stability=no out=$tmp/s.frc
frc from=126 to=138 harmonics=3 samples=128 tol=1e-9 record={v2 v3} stability=no sector=no quiet=yes out=$tmp/w.frc" \
	>"$tmp/out" 2>"$tmp/err"
res=$(awk 'FNR == NR && !/^#/ { a[$1] = $2; b[$1] = $3; ns++; next }
	!/^#/ { nw++; if ($1 in a) { m++; for (i = 2; i <= 3; i++) { s = i == 2 ? a[$1] : b[$1]; d = (s - $i) / $i; if (d < 0) d = -d; if (d > w) w = d } } }
	END { printf "%d %d %d %.3g\n", ns, nw, m, w }' "$tmp/s.frc" "$tmp/w.frc" 2>/dev/null)
if [ -n "$res" ] && echo "$res" | awk '{ exit !($1 >= 20 && $3 >= 0.8 * $2 && $4 <= 1e-7) }' &&
	grep -q '^sector: 1 of 4 blades, engine order 2$' "$tmp/err"; then
	pass sector-frc-equals-whole-ring
else
	fail sector-frc-equals-whole-ring "sector points, ring points, matched, worst: $res; $(head -c 300 "$tmp/err")"
fi

# refusals of sector=yes; and a mistuned ring is solved whole, silently
check_refused() {   # name, commands, words the message must hold
	"$bin" -c "$2" >"$tmp/out" 2>"$tmp/err"
	if grep -q "sector" "$tmp/err" && grep -q "$3" "$tmp/err"; then
		pass "$1"
	else
		fail "$1" "$(head -c 300 "$tmp/err")"
	fi
}
check_refused sector-yes-row-refused "reference blades=2; speed rpm=263.3; excite harmonic amplitude=15 frequency=131.65
hbm sector=yes quiet=yes" "not a ring"
check_refused sector-yes-mistuned-refused "$ring; extension detuning-mass dm=0.01 blade=2
hbm sector=yes quiet=yes stability=no" "mistuned"
check_refused sector-yes-non-integer-order-refused "$ring; excite harmonic amplitude=15 frequency=131.65 phase_deg=50
frc from=130 to=132 sector=yes quiet=yes" "is not an integer"
"$bin" -c "$ring; extension detuning-mass dm=0.01 blade=2
hbm name=m record={v2} harmonics=3 samples=128 stability=no
puts [stat peak signal=v2 run=m]" >"$tmp/out" 2>"$tmp/err"
if grep -q '^hbm m: .* (12 contact dofs)' "$tmp/err" && ! grep -q '^sector:' "$tmp/err" && grep -q '^0\.00' "$tmp/out"; then
	pass sector-mistuned-ring-solved-whole
else
	fail sector-mistuned-ring-solved-whole "$(head -c 300 "$tmp/err") $(head -c 100 "$tmp/out")"
fi

# the 60-blade ring on its sector: every blade recorded; at sigma = pi the
# wave alternates, so blade 37's peak is blade 2's (half a period later)
# and blade 2's is that of the 4-blade ring (the same alternating wave)
"$bin" -c "reference blades=60 ring=yes; speed rpm=263.3; friction law=paper d=2
excite harmonic amplitude=15 frequency=131.65
hbm name=s harmonics=5 samples=256 record={v2 v37} stability=no
puts \"60 [stat peak signal=v2 run=s] [stat peak signal=v37 run=s]\"
$ring
hbm name=f harmonics=5 samples=256 record={v2} stability=no quiet=yes
puts \"4 [stat peak signal=v2 run=f]\"" >"$tmp/out" 2>"$tmp/err"
if grep -q '^sector: 1 of 60 blades, engine order 30$' "$tmp/err" &&
	awk '/^60 / { a = $2; b = $3 } /^4 / { c = $2 }
	     function ab(x) { return x < 0 ? -x : x }
	     END { exit !(a > 0 && ab(a - b) <= 1e-9 * a && ab(a - c) <= 1e-9 * a) }' "$tmp/out"; then
	pass sector-ring60-every-blade
else
	fail sector-ring60-every-blade "$(tr '\n' '|' <"$tmp/out") $(head -c 300 "$tmp/err")"
fi
