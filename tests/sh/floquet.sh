#!/bin/sh
# tests/sh/floquet.sh: the stability of hbm and frc (stability=). On the
# reduced couple at task-1 conditions: Hill's method and the CVODES
# monodromy, two independent computations, give the same largest |Floquet
# multiplier| (within 0.2 %) and verdict; auto names the method it took;
# frc on a reduced model computes the stability at every point by default,
# on the full couple only at the first point and the folds and says so on
# stderr; a bad method is refused with the choices.
bin=$(pwd)/bladesh
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bladesh-floquet.XXXXXX") || { echo "FAIL floquet-tmpdir"; exit 1; }
trap 'rm -rf "$tmp"' EXIT
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1: $2"; }
model='reference blades=2; speed rpm=263.3; friction law=paper d=2; excite harmonic amplitude=15 frequency=131.65'

"$bin" -c "$model; hbm name=h reduce=2 harmonics=5 stability=hill; hbm name=m reduce=2 harmonics=5 stability=monodromy
hbm name=a reduce=2 harmonics=5" >/dev/null 2>"$tmp/err"
h=$(sed -n 's/^hbm h: .*floquet max \([0-9.e+-]*\) (stable) by Hill.s method.*/\1/p' "$tmp/err")
m=$(sed -n 's/^hbm m: .*floquet max \([0-9.e+-]*\) (stable) by the monodromy (|y(T) - y(0)| .*/\1/p' "$tmp/err")
if [ -n "$h" ] && [ -n "$m" ] && awk -v h="$h" -v m="$m" 'BEGIN { exit !((h - m)^2 < (0.002 * m)^2 && m < 1) }'; then
	pass floquet-hill-equals-monodromy
else
	fail floquet-hill-equals-monodromy "Hill '$h', monodromy '$m': $(head -c 400 "$tmp/err")"
fi
grep -q '^hbm a: .*(stable) by Hill.s method' "$tmp/err" && pass floquet-auto-takes-hill ||
	fail floquet-auto-takes-hill "$(grep '^hbm a' "$tmp/err" | head -c 300)"

# frc, reduced: every point has its floquet_max (none carried, no note)
"$bin" -c "$model; frc from=128 to=131 record={v2} reduce=2 harmonics=5 quiet=yes out=-" >"$tmp/frc" 2>"$tmp/err"
n=$(grep -vc '^#' "$tmp/frc")
if [ "$n" -ge 3 ] && awk '!/^#/ && ($3 != 0 && $3 != 1 || $4 == "-") { bad = 1 } END { exit bad }' "$tmp/frc" &&
	! grep -q 'carried' "$tmp/err"; then
	pass floquet-frc-reduced-every-point
else
	fail floquet-frc-reduced-every-point "$n points: $(head -3 "$tmp/frc" | tr '\n' '|') $(head -c 300 "$tmp/err")"
fi

# frc, full couple: the fold rule, said on stderr even with quiet=yes
"$bin" -c "$model; frc from=120 to=124 record={v2} quiet=yes out=-" >"$tmp/frc" 2>"$tmp/err"
n=$(grep -vc '^#' "$tmp/frc")
k=$(awk '!/^#/ && $4 != "-" { k++ } END { print k + 0 }' "$tmp/frc")
if [ "$n" -ge 3 ] && grep -q "stability (hill) computed at $k of $n points.*carried from the point before" "$tmp/err"; then
	pass floquet-frc-full-says-carried
else
	fail floquet-frc-full-says-carried "$n points, $k computed: $(head -c 400 "$tmp/err")"
fi

"$bin" -c "$model; hbm stability=maybe" >/dev/null 2>"$tmp/err"
grep -q "key 'stability': expected one of auto, hill, monodromy, no" "$tmp/err" && pass floquet-bad-method-refused ||
	fail floquet-bad-method-refused "$(head -c 200 "$tmp/err")"
exit 0
