#!/bin/sh
# tests/sh/frcparam.sh: frc param= against independent values. Without
# friction (law=none) the response is linear in the amplitude F0, exactly
# (every v2_amp / F0 the same, and hbm's at 15 N); in the speed the curve's
# points equal hbm solved at those values (speed rpm=), and so do they in m_e
# with friction (law tanh at 263.3 rpm: m_e moves the element and its
# centrifugal normal load; without friction the response at these
# conditions leaves the element at rest: |v2| is the same to 1e-12 for every
# m_e, nothing to test). In the pull (law tanh, at rest so that F_p is the
# whole normal load) the curve starts at the free system (hbm with law=none)
# and ends stuck: the slip is 1e-4 of its free value and |v2| that of a
# nearly rigid contact (hbm at 1e6 N) within 1e-4, and equals hbm at its
# own last load. Bad ranges are refused with the range expected.
bin=$(pwd)/bladesh
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bladesh-frcparam.XXXXXX") || { echo "FAIL frcparam-tmpdir"; exit 1; }
trap 'rm -rf "$tmp"' EXIT
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1: $2"; }
lin='reference blades=2; speed rpm=263.3; friction law=none; excite harmonic amplitude=15 frequency=131.65'
hbk='record={v2} harmonics=3 samples=64 quiet=yes stability=no'

# amplitude: linear
"$bin" -c "$lin; frc param=amplitude from=2 to=30 $hbk out=-
hbm name=s $hbk; puts \"# hbm [stat peak signal=v2 run=s]\"" >"$tmp/amp" 2>"$tmp/err"
if head -1 "$tmp/amp" | grep -q '^# amplitude/N v2_amp/m stable floquet_max$' &&
	awk '/^# hbm/ { h = $3 / 15 } !/^#/ { n++; r[n] = $2 / $1; if (n == 1) first = $1; last = $1 }
	END { bad = !(n >= 5 && first == 2 && last == 30 && h > 0)
	      for (i = 1; i <= n; i++) if ((r[i] - h)^2 > (1e-9 * h)^2) bad = 1; exit bad }' "$tmp/amp"; then
	pass frcparam-amplitude-linear
else
	fail frcparam-amplitude-linear "$(head -4 "$tmp/amp" | tr '\n' '|') $(tail -1 "$tmp/amp") $(head -c 300 "$tmp/err")"
fi

# me and speed: 3 points of the curve (first, middle, last) against hbm there
# check_at NAME PARAM FROM TO SETTER MODEL KEYS: SETTER is the command that sets
# the value
check_at() {
	"$bin" -c "$6; frc param=$2 from=$3 to=$4 $7 out=-" >"$tmp/$1" 2>"$tmp/err"
	n=$(grep -vc '^#' "$tmp/$1")
	pts=$(awk -v n="$n" '!/^#/ { i++; if (i == 1 || i == int((n + 1) / 2) || i == n) print $1, $2 }' "$tmp/$1")
	script="$6"
	while read -r p a; do
		script="$script; $5=$p; hbm name=s $7; puts \"$p $a [stat peak signal=v2 run=s]\""
	done <<EOT
$pts
EOT
	"$bin" -c "$script" >"$tmp/$1.cmp" 2>>"$tmp/err"
	if [ "$n" -ge 5 ] && [ "$(wc -l <"$tmp/$1.cmp")" -eq 3 ] &&
		awk '{ d = ($2 - $3) / $3; if (d * d > 1e-12 || $3 <= 0) bad = 1 } END { exit bad }' "$tmp/$1.cmp"; then
		pass "frcparam-$1-matches-hbm"
	else
		fail "frcparam-$1-matches-hbm" "$n points; $(tr '\n' '|' <"$tmp/$1.cmp") $(head -c 300 "$tmp/err")"
	fi
}
check_at me me 0.005 0.03 'friction-element mass' 'reference blades=2; speed rpm=263.3; friction law=tanh f=0.3 ceps=0.01; excite harmonic amplitude=15 frequency=131.65' 'record={v2} harmonics=5 samples=256 quiet=yes stability=no'
check_at speed speed 100 400 'speed rpm' "$lin" "$hbk"
head -1 "$tmp/speed" | grep -q '^# speed/rpm v2_amp/m' && pass frcparam-speed-header ||
	fail frcparam-speed-header "$(head -1 "$tmp/speed")"

# pull: from free to stuck
tanh='reference blades=2; friction law=tanh f=0.3 ceps=0.01; excite harmonic amplitude=15 frequency=131.65'
hbp='record={v2 slipA1} harmonics=5 samples=256 quiet=yes stability=no'
"$bin" -c "$tanh; frc param=pull from=0 to=1000 $hbp out=-
friction-element pull=1000; hbm name=s $hbp; puts \"# hbm1000 [stat peak signal=v2 run=s]\"
friction-element pull=1e6; hbm name=s $hbp; puts \"# hbmstuck [stat peak signal=v2 run=s]\"
friction law=none; friction-element pull=0; hbm name=s $hbp; puts \"# hbmfree [stat peak signal=v2 run=s]\"" \
	>"$tmp/pull" 2>"$tmp/err"
awk '/^# hbm1000/ { h = $3 } /^# hbmstuck/ { st = $3 } /^# hbmfree/ { fr = $3 }
	!/^#/ { n++; if (n == 1) { p0 = $1; a0 = $2; s0 = $3 } p1 = $1; a1 = $2; s1 = $3 }
	END { print n, p0, a0, s0, p1, a1, s1, h, st, fr }' "$tmp/pull" >"$tmp/pull.sum"
read -r n p0 a0 s0 p1 a1 s1 h st fr <"$tmp/pull.sum"
if [ -n "$fr" ] && awk -v p0="$p0" -v a0="$a0" -v fr="$fr" 'BEGIN { exit !(p0 == 0 && (a0 - fr)^2 <= (1e-9 * fr)^2) }'; then
	pass frcparam-pull-free-limit
else
	fail frcparam-pull-free-limit "$(cat "$tmp/pull.sum") $(head -c 300 "$tmp/err")"
fi
if [ -n "$st" ] && awk -v p1="$p1" -v a1="$a1" -v s0="$s0" -v s1="$s1" -v h="$h" -v st="$st" \
	'BEGIN { exit !(p1 == 1000 && s1 < 1e-4 * s0 && (a1 - h)^2 <= (1e-6 * h)^2 && (a1 - st)^2 <= (1e-4 * st)^2) }'; then
	pass frcparam-pull-stuck-limit
else
	fail frcparam-pull-stuck-limit "$(cat "$tmp/pull.sum") $(head -c 300 "$tmp/err")"
fi

# reduced (reduce=2): each move reduces the new system; a kept dof (v2) and
# an interior one recovered through the reduction (v1_3) end equal to hbm
# on the reduced model at the last pull (the recovery once read a freed
# reduction)
"$bin" -c "$tanh; frc name=c param=pull from=0 to=50 reduce=2 record={v2 v1_3} quiet=yes stability=no
friction-element pull=50; hbm name=h reduce=2 record={v2 v1_3} quiet=yes stability=no
puts \"[stat peak signal=v2_amp run=c last=0] [stat peak signal=v2 run=h] [stat peak signal=v1_3_amp run=c last=0] [stat peak signal=v1_3 run=h]\"" >"$tmp/red" 2>"$tmp/err"
if awk '{ exit !(NF == 4 && ($1 - $2)^2 <= (1e-6 * $2)^2 && ($3 - $4)^2 <= (1e-6 * $4)^2 && $3 > 0) }' "$tmp/red"; then
	pass frcparam-reduced-interior-signal
else
	fail frcparam-reduced-interior-signal "$(cat "$tmp/red") $(head -c 300 "$tmp/err")"
fi

# bad input
bad() {
	"$bin" -c "$lin; frc $2 $hbk" >/dev/null 2>"$tmp/err"
	grep -q "$3" "$tmp/err" && pass "frcparam-bad-$1" || fail "frcparam-bad-$1" "$(head -c 300 "$tmp/err")"
}
bad pull-negative 'param=pull from=-1 to=10' 'param=pull from = -1 to 10 N: both must be >= 0'
bad me-zero 'param=me from=0 to=0.01' 'param=me from = 0 to 0.01 kg: both must be > 0'
bad speed-zero 'param=speed from=0 to=300' 'no limit at rest'
bad unknown 'param=mass from=1 to=2' 'expected one of frequency, amplitude, pull, me, speed'
bad frequency-zero 'from=0 to=10' 'both must be > 0'
exit 0
