#!/bin/sh
# tests/sh/newuser.sh: what a new user tripped over (issue 15). A run or hbm
# whose friction element carries no normal force warns (once for a given
# state), and so does the inter-blade phase at rest; show prints the normal
# forces (32) and sigma, checked against the formulas of the model.
bin=$(pwd)/bladesh
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bladesh-nu.XXXXXX") || { echo "FAIL newuser-tmpdir"; exit 1; }
trap 'rm -rf "$tmp"' EXIT
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1: $2"; }

# at rest without pull: one warning and one note for two runs; none once a pull is set
"$bin" -c "reference; friction law=paper d=2; excite harmonic amplitude=15 frequency=131.65
run duration=0.005 quiet=yes; run duration=0.005 quiet=yes
friction-element pull=10; excite harmonic amplitude=15 frequency=131.65 phase_deg=180; run duration=0.005 quiet=yes" >"$tmp/out" 2>"$tmp/err"
if [ "$(grep -c '^warning: friction element 1 carries no normal force (speed 0 rpm, pull 0 N): the friction law does nothing there' "$tmp/err")" = 1 ] &&
	[ "$(grep -c '^note: at rest the magnet.s inter-blade phase 2 pi f dtheta / omega0 has no value: the blades are excited in phase (0 deg)' "$tmp/err")" = 1 ] &&
	[ "$(grep -c . "$tmp/err")" = 2 ]; then
	pass newuser-no-normal-force-warned-once
else
	fail newuser-no-normal-force-warned-once "$(cat "$tmp/err")"
fi

# hbm warns the same way; friction law=none does not warn
"$bin" -c "reference; excite harmonic amplitude=15 frequency=131.65 phase_deg=180; hbm quiet=yes stability=no harmonics=1 samples=16
friction law=none; run duration=0.002 quiet=yes" >"$tmp/out" 2>"$tmp/err"
if [ "$(grep -c '^warning: friction element 1 carries no normal force' "$tmp/err")" = 1 ] && [ "$(grep -c . "$tmp/err")" = 1 ]; then
	pass newuser-hbm-warns-law-none-not
else
	fail newuser-hbm-warns-law-none-not "$(cat "$tmp/err")"
fi

# show: N_A = F_C cos(beta + delta) / sin(beta), N_B = F_C cos(delta) / sin(beta),
# F_C = F_p + m_e r_e omega0^2 (reference: beta 30, delta 10 deg, m_e 0.0108 kg,
# r_e 0.45 m); sigma = 2 pi f dtheta / omega0 = 180 deg at 263.3 rpm, 131.65 Hz
"$bin" -c "reference; speed rpm=263.3; friction-element pull=2; excite harmonic amplitude=15 frequency=131.65; show" >"$tmp/out" 2>"$tmp/err"
na=$(awk '$1 == "normal_force_A1_N:" { print $2 }' "$tmp/out"); nb=$(awk '$1 == "normal_force_B1_N:" { print $2 }' "$tmp/out")
sg=$(awk '$1 == "interblade_phase_deg:" { print $2 }' "$tmp/out")
if [ -n "$na" ] && awk -v a="$na" -v b="$nb" -v s="$sg" 'BEGIN { pi = atan2(0, -1); w = 263.3 * 2 * pi / 60; fc = 2 + 0.0108 * 0.45 * w * w
	ea = fc * cos(40 * pi / 180) / sin(30 * pi / 180); eb = fc * cos(10 * pi / 180) / sin(30 * pi / 180)
	sig = 2 * pi * 131.65 * (6 * pi / 180) / w * 180 / pi
	exit !((a - ea)^2 < (1e-5 * ea)^2 && (b - eb)^2 < (1e-5 * eb)^2 && (s - sig)^2 < 1e-6) }'; then
	pass newuser-show-normal-forces-and-phase
else
	fail newuser-show-normal-forces-and-phase "N_A $na N_B $nb sigma $sg: $(tail -5 "$tmp/out" | tr '\n' '|')"
fi
"$bin" -c "reference; excite harmonic amplitude=15 frequency=131.65; show" >"$tmp/out" 2>"$tmp/err"
if grep -q '^interblade_phase_deg: 0 (at rest: no magnet phase, blades in phase)$' "$tmp/out" && grep -q '^normal_force_B1_N: 0$' "$tmp/out"; then
	pass newuser-show-at-rest
else
	fail newuser-show-at-rest "$(tail -4 "$tmp/out" | tr '\n' '|')"
fi

# Ctrl-C in a script: the run stops, its out= file is written with the
# samples so far, the script ends with a message and the status 130
cd "$tmp" || exit 1
printf 'reference; speed rpm=263.3; excite harmonic amplitude=15 frequency=131.65\nrun name=long duration=20 out=long.dat record={v2}\nputs after\n' >long.bsh
"$bin" long.bsh >long.out 2>long.err &
pid=$!
sleep 2
kill -INT $pid
wait $pid
st=$?
rows=$(grep -vc '^#' long.dat 2>/dev/null)
if [ "$st" = 130 ] && [ "$(head -1 long.dat 2>/dev/null)" = '# t/s v2/m' ] && [ "${rows:-0}" -gt 10 ] &&
	grep -q "^long.bsh:2:1: run long interrupted at t = .* s; the $rows samples so far are kept and written to long.dat$" long.err &&
	grep -q '^bladesh: interrupted (Ctrl-C)$' long.err && ! grep -q after long.out && ! ls long.dat.tmp.* >/dev/null 2>&1; then
	pass newuser-sigint-script
else
	fail newuser-sigint-script "status $st, $rows rows; $(head -c 300 long.err)"
fi

# smaller things (issue 15, item 10) and sampling (item 9), each with its message
cd "$tmp" || exit 1
nu() {   # NAME EXPECTED-STDERR-TEXT SCRIPT
	"$bin" -c "$3" >nu.out 2>nu.err
	if grep -q -- "$2" nu.err; then pass "newuser-$1"; else fail "newuser-$1" "$(head -c 300 nu.err)"; fi
}
lin='reference; friction law=none'
nu duration-blamed "key 'duration': dt = 0.0001 over 1e+300 s gives" "$lin; run duration=1e300"
nu record-twice "key 'record': 'v2' is listed twice (items 1 and 2)" "$lin; run duration=0.001 quiet=yes record={v2 v2}"
nu run-replaced '^note: a replaces the earlier result of that name$' "$lin; run name=a duration=0.001 quiet=yes; run name=a duration=0.001 quiet=yes"
nu size-range "key 'size': got '10x10'; expected WxH in pixels, each 50 ... 10000" "$lin; run duration=0.001 quiet=yes; plot png=x.png size=10x10"
nu stat-which "stat: which statistic? expected peak, max, min, mean, rms, ptp or tpeak first" "$lin; run duration=0.001 quiet=yes; stat signal=v2"
nu dt-aliases 'warning: dt = 0.3 s gives 3.33e-06 samples a period of the 1e+06 Hz excitation (fewer than 10): the record aliases it' \
	"$lin; excite harmonic amplitude=1 frequency=1e6 phase_deg=0; run duration=0.2 dt=0.3 quiet=yes"
nu few-samples '^warning: dt = 0.3 s over 0.2 s gives 2 samples$' "$lin; run duration=0.2 dt=0.3 quiet=yes"
nu pulses-missed 'warning: dt = 0.003 s is longer than half the pulse width 0.00566 s' \
	"$lin; excite pulses amplitude=15 period=0.0076 width=0.00566; run duration=0.01 quiet=yes dt=0.003"
# and a well-sampled run says nothing
"$bin" -c "$lin; excite harmonic amplitude=1 frequency=131.65 phase_deg=180; run duration=0.01 quiet=yes" >nu.out 2>nu.err
if [ ! -s nu.err ]; then pass newuser-quiet-when-fine; else fail newuser-quiet-when-fine "$(head -c 300 nu.err)"; fi

# help by topic, apropos (item 7): every bladesh command has a topic, so the
# language group holds the interpreter's built-ins only
"$bin" -c 'help' >help.out 2>help.err
lang=$("$bin" -c 'help language' | awk '/^  [^ ]/ { print $1 }' | tr '\n' ' ')
builtins='append break catch concat continue echo error eval expr for foreach format global if incr info join lappend lindex list llength lrange lreverse lsearch lset lsort proc puts range return set split string subst unset uplevel upvar while '
if [ "$lang" = "$builtins" ] && [ "$(grep -c '(help [a-z]*):$' help.out)" = 9 ]; then
	pass newuser-help-topics
else
	fail newuser-help-topics "language: $lang; groups $(grep -c '(help [a-z]*):$' help.out)"
fi
steady=$("$bin" -c 'help steady' | awk '/^  [^ ]/ { print $1 }' | tr '\n' ' ')
[ "$steady" = 'frc hbm ' ] && pass newuser-help-steady || fail newuser-help-steady "$steady"
"$bin" -c 'apropos hysteresis' >ap.out 2>ap.err
if [ "$(awk '/^  [^ ]/ { print $1 }' ap.out)" = plot ]; then pass newuser-apropos; else fail newuser-apropos "$(cat ap.out ap.err)"; fi
"$bin" -c 'apropos zzqqxx' >ap.out 2>ap.err
if [ $? = 0 ] && [ ! -s ap.out ] && grep -q "^apropos: no command mentions 'zzqqxx'$" ap.err; then pass newuser-apropos-none; else fail newuser-apropos-none "$(cat ap.err)"; fi

# x-y plots (item 2): the friction characteristic, ftB1 against slipB1
"$bin" -c "reference; speed rpm=263.3; excite harmonic amplitude=15 frequency=131.65; run duration=0.01 quiet=yes record={slipB1 ftB1}
plot x=slipB1 signals=ftB1 script=xy.gp png=xy.png" >/dev/null 2>xy.err
if grep -q '^set xlabel "slipB1 (m/s)"$' xy.gp && grep -q '^plot \$run0 using 1:2 with lines' xy.gp; then pass newuser-plot-xy; else fail newuser-plot-xy "$(grep -e xlabel -e '^plot' xy.gp) $(head -c 200 xy.err)"; fi
nu plot-x-unknown "key 'x': run run1 did not record 'v9'" "$lin; run duration=0.001 quiet=yes; plot x=v9 signals=v2"

# modes label a mode by where its kinetic energy is (item 3): the couple's
# mode 1 at rest (96.08 Hz) is the friction element on its springs, and with
# m_e = 0.005 kg it moves to about 145 Hz, still the element's
"$bin" -c 'reference; modes count=3' >m1.out 2>/dev/null
"$bin" -c 'reference; friction-element mass=0.005; modes count=3' >m2.out 2>/dev/null
if awk '$1 == 1 && $4 == "element" && $2 > 96 && $2 < 96.2 { ok = 1 } END { exit !ok }' m1.out &&
	awk '$4 == "element" && $2 > 144 && $2 < 146 { ok = 1 } END { exit !ok }' m2.out &&
	awk '$1 == 2 && $4 == "bending" { ok = 1 } END { exit !ok }' m1.out; then
	pass newuser-modes-element-label
else
	fail newuser-modes-element-label "$(cat m1.out m2.out | tr '\n' '|')"
fi

# the model's own manual (item 4): it renders, and covers the model
page=$(dirname "$bin")/man/bladesh-model.7
missing=""
if mandoc -Tascii "$page" 2>/dev/null | sed 's/.\x08//g' >model.txt && [ -s model.txt ]; then
	for w in 'BEAM ELEMENT' 'SHROUD' 'DAMPING' 'FRICTION ELEMENT' 'FRICTION LAWS' 'EXCITATION' \
		'REFERENCE PARAMETER SET' 'DEPARTURES FROM THE PRINTED PAPER' 'N_A = F_C cos(beta + delta) / sin(beta)' 'm_s = 0.23197 kg'; do
		grep -qF "$w" model.txt || missing="$missing|$w"
	done
else
	missing="mandoc failed"
fi
[ -z "$missing" ] && pass newuser-model-manual || fail newuser-model-manual "$missing"

# plots (item 2): three units, three panels; a constant signal's range set
# (gnuplot says nothing on stderr); the default title says what was run
"$bin" -c "reference; speed rpm=263.3; friction law=paper d=2; excite harmonic amplitude=15 frequency=131.65
run name=d2 duration=0.01 record={v2 slipB1 ftB1 nB1} quiet=yes
plot signals={v2 slipB1 ftB1} script=p3.gp png=p3.png
plot signals={v2 nB1} script=p2.gp png=p2.png" >/dev/null 2>plot.err
if grep -q '^set multiplot layout 3,1 title "d2: run of 2 blades at 263.3 rpm, harmonic 15 N at 131.65 Hz, law (31) d=2"$' p3.gp &&
	[ "$(grep -c '^plot ' p3.gp)" = 3 ] && grep -q '^set y2range \[6.5' p2.gp && grep -q 'format y "%.1s%c"' p2.gp &&
	{ ! command -v gnuplot >/dev/null 2>&1 || [ ! -s plot.err ]; }; then
	pass newuser-plot-panels-range-title
else
	fail newuser-plot-panels-range-title "$(grep -e multiplot -e range p3.gp p2.gp | tr '\n' '|') $(head -c 200 plot.err)"
fi

# a pasted no-break space in a command name is shown (item 10)
"$bin" -c "$(printf 'reference\302\240blades=2')" >nb.out 2>nb.err
if [ $? -ne 0 ] && grep -q "unknown command 'reference<U+00A0>blades=2': it holds an invisible character" nb.err; then
	pass newuser-invisible-character
else
	fail newuser-invisible-character "$(head -c 300 nb.err)"
fi

# the progress line gives the time left (item 10); it prints at a terminal
# only, so this needs script(1) for a pseudo-terminal
if command -v script >/dev/null 2>&1; then
	script -qec "$bin -c 'reference; speed rpm=263.3; excite harmonic amplitude=15 frequency=131.65; run duration=1 quiet=yes'" /dev/null >eta.out 2>&1 </dev/null
	if tr '\r' '\n' <eta.out | grep -q 'run run1: t = .* s of 1 ([0-9]*%, about [0-9]* s left)'; then
		pass newuser-progress-time-left
	else
		fail newuser-progress-time-left "$(tr '\r' '\n' <eta.out | head -c 300)"
	fi
else
	echo "SKIP newuser-progress-time-left: script(1) is not installed"
fi
