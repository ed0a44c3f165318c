#!/bin/sh
# tests/sh/diagnose.sh: diagnose must find an effect hidden in a record
# (issue 5). bladesh makes each record on the identification rig of
# MODEL.md section 7 (n = 0, F_p = 10 N, 15 N at f1 on both blades in
# opposite phase), shortened for test time: switch-off at 0.1 s, record to
# 0.25 s at 5 kHz, with one extension switched on (or none, or an effect
# outside the catalogue), and record adds Gaussian noise of 2 um (seed 7).
# The diagnose run sees only the record file and the base model; every case
# tries the same candidates (contact-stiffness, detuning-mass,
# quadratic-damping, sensor-offset; friction-parameters is left out for
# time), fits on [0, 0.15] s and judges on (0.15, 0.25] s, with the
# Craig-Bampton reduction (4 modes per blade) and rtol 1e-4.
#   detuning-mass dm = 3 g on blade 1        named, dm within 3 sigma
#   quadratic-damping cq = 5 kg/m            named, cq within 3 sigma
#   nothing                                  cause: none
#   k_e = 2600 N/m instead of 2000 (outside the catalogue, k_e not fitted)
#                                            cause: unexplained
# and extend adds the fitted detuning to the model: the held-out RMS error
# of compare drops to the noise. Three more cases each make their own
# records (case_own):
#   sensor-offset e = 3 cm on blade 2, the record maps vs2; its torsion part
#     lives in the forced phase, so the held-out data are a second record
#     at 20 N (holdout_record=, holdout_setup=); noise 0.5 um, 8 modes per
#     blade (the reduction's error at 4 biases e)  named, e within 3 sigma
#   friction-parameters: the true d is 6 s/m, not 2 (fd fitted as base)
#                                            named, d within 3 sigma
#   contact-stiffness k_t = 1e5 N/m (the record made with the full model),
#     candidates contact-stiffness, detuning-mass, quadratic-damping and
#     friction-parameters                    named, k_t within 3 sigma
#   a forced rotating run (263.3 rpm, 15 N at f1, no switch-off) with
#     quadratic-damping cq = 5 kg/m, fit [0, 0.2] s, held out (0.2, 0.3] s
#                                            named, cq within 3 sigma

NAME=diagnose
. tests/shlib.sh

rig='reference blades=2
friction-element pull=10
excite harmonic amplitude=15 frequency=131.65 phase_deg=180 off=0.1'
noise=2e-6

# case NAME TRUTH: makes the record with TRUTH on, then a diagnose script
# that knows nothing of it; runs both.
case_run() {
	printf '%s\n%s\nrun name=truth duration=0.25 dt=2e-4 record={v2} out=%s quiet=yes\n' \
		"$rig" "$2" "$tmp/$1.dat" >"$tmp/$1.truth.bsh"
	cat >"$tmp/$1.bsh" <<BSH
$rig
record rig file=$tmp/$1.dat noise=$noise seed=7
diagnose fit=0:0.15 reduce=4 rtol=1e-4 quiet=yes candidates={contact-stiffness detuning-mass quadratic-damping sensor-offset}
$3
BSH
	"$bin" "$tmp/$1.truth.bsh" >/dev/null 2>"$tmp/$1.err" && "$bin" "$tmp/$1.bsh" >"$tmp/$1.out" 2>>"$tmp/$1.err"
	echo $? >"$tmp/$1.rc"
}

# case_own NAME TRUTH DIAGNOSE: TRUTH makes the records in $tmp (cd'd),
# DIAGNOSE (with the rig model) reads them.
case_own() {
	printf '%s\n' "$2" >"$tmp/$1.truth.bsh"
	printf '%s\n%s\n' "$rig" "$3" >"$tmp/$1.bsh"
	(cd "$tmp" && "$bin" "$1.truth.bsh" >/dev/null 2>"$1.err" && "$bin" "$1.bsh" >"$1.out" 2>>"$1.err"
	 echo $? >"$1.rc")
}

exc20='excite harmonic amplitude=20 frequency=131.65 phase_deg=180 off=0.1'
rot='reference blades=2
speed rpm=263.3
excite harmonic amplitude=15 frequency=131.65'
own_cases() {
	case_own so "$rig
extension sensor-offset e=0.03 blade=2
run name=a duration=0.25 dt=2e-4 record={vs2} out=so15.dat quiet=yes
$exc20
run name=b duration=0.25 dt=2e-4 record={vs2} out=so20.dat quiet=yes" "record rig15 file=so15.dat noise=5e-7 seed=7
record rig20 file=so20.dat noise=5e-7 seed=8
diagnose record=rig15 holdout_record=rig20 holdout_setup={$exc20} reduce=8 rtol=1e-4 quiet=yes candidates={detuning-mass quadratic-damping sensor-offset}" &
	case_own cs "$rig
extension contact-stiffness kt=1e5
run name=truth duration=0.25 dt=2e-4 record={v2} out=cs.dat quiet=yes" "record rig file=cs.dat noise=$noise seed=7
diagnose fit=0:0.15 reduce=4 rtol=1e-4 quiet=yes candidates={contact-stiffness detuning-mass quadratic-damping friction-parameters}" &
	wait
	case_own fp "$rig
friction d=6
run name=truth duration=0.25 dt=2e-4 record={v2} out=fp.dat quiet=yes" "record rig file=fp.dat noise=$noise seed=7
diagnose fit=0:0.15 reduce=4 rtol=1e-4 quiet=yes candidates={detuning-mass quadratic-damping friction-parameters}" &
	wait
	case_own rot "$rot
extension quadratic-damping cq=5
run name=truth duration=0.3 dt=2e-4 record={v2} out=rot.dat quiet=yes" "$rot
record rot file=rot.dat noise=$noise seed=7
diagnose fit=0:0.2 reduce=4 rtol=1e-4 quiet=yes candidates={detuning-mass quadratic-damping sensor-offset}"
}

cases() {
	case_run dm "extension detuning-mass dm=0.003 blade=1" 'set before [compare from=0.15 spectrum=no]
extend detuning-mass
set after [compare from=0.15 spectrum=no]
puts "heldout_before_m: $before"
puts "heldout_after_m: $after"' &
	case_run qd "extension quadratic-damping cq=5" &
	wait
	case_run none "" &
	case_run ke "friction-element stiffness=2600" &
	wait
	own_cases
}
cases

ok() {
	if [ "$(cat "$tmp/$1.rc")" = 0 ]; then return 0; fi
	fail "diagnose-$1" "exit status $(cat "$tmp/$1.rc"): $(tail -n 3 "$tmp/$1.err" | tr '\n' '|')"
	return 1
}
summary() {
	echo "# diagnose $1: cause $(fig "$tmp/$1.out" cause), confidence $(fig "$tmp/$1.out" confidence)," \
		"base held-out $(fig "$tmp/$1.out" base_holdout_over_noise) noise, $2, $(fig "$tmp/$1.out" wall_s) s" >&2
}

if ok dm; then
	o=$tmp/dm.out
	dm=$(fig "$o" best_dm) se=$(fig "$o" best_dm_se)
	summary dm "dm = $dm +- $se (true 0.003)"
	check diagnose-dm-named "\"$(fig "$o" cause)\" == \"detuning-mass\""
	check diagnose-dm-confident "\"$(fig "$o" confidence)\" == \"high\""
	check diagnose-dm-within-3se "($dm - 0.003)^2 <= 9 * $se^2 && $se > 0 && $se < 0.0003"
	check diagnose-dm-table "$(grep -c '^[0-9]' "$o") == 5"
	check diagnose-dm-header "\"$(head -n 1 "$o" | cut -d' ' -f1-4)\" == \"# rank candidate k\""
	check extend-dm-heldout "$(fig "$o" heldout_after_m) < 1.3 * $noise && $(fig "$o" heldout_before_m) > 5 * $(fig "$o" heldout_after_m)"
	grep -q '^extended: detuning-mass' "$o" && grep -q '^source: diagnose' "$o" && pass extend-dm-from-diagnose ||
		fail extend-dm-from-diagnose "$(grep -A3 '^extended' "$o" | tr '\n' '|')"
fi
if ok qd; then
	o=$tmp/qd.out
	cq=$(fig "$o" best_cq) se=$(fig "$o" best_cq_se)
	summary qd "cq = $cq +- $se (true 5)"
	check diagnose-qd-named "\"$(fig "$o" cause)\" == \"quadratic-damping\""
	check diagnose-qd-last-line "\"$(tail -n 1 "$o" | cut -d' ' -f1)\" == \"cause:\""
	check diagnose-qd-within-3se "($cq - 5)^2 <= 9 * $se^2 && $se > 0 && $se < 1"
fi
if ok none; then
	summary none "control"
	check diagnose-control-none "\"$(fig "$tmp/none.out" cause)\" == \"none\""
	check diagnose-control-at-noise "$(fig "$tmp/none.out" base_holdout_over_noise) <= 1.2"
fi
if ok ke; then
	o=$tmp/ke.out
	summary ke "k_e 2600 N/m, partial $(fig "$o" partial)"
	check diagnose-outside-catalogue-unexplained "\"$(fig "$o" cause)\" == \"unexplained\""
	check diagnose-outside-catalogue-above-noise "$(fig "$o" base_holdout_over_noise) > 1.5"
fi

# named NAME CAUSE PARAM TRUE: the cause, and the parameter within 3 sigma
named() {
	o=$tmp/$1.out
	v=$(fig "$o" "best_$3") se=$(fig "$o" "best_$3_se")
	summary "$1" "$3 = $v +- $se (true $4)"
	check "diagnose-$1-named" "\"$(fig "$o" cause)\" == \"$2\""
	check "diagnose-$1-within-3se" "($v - $4)^2 <= 9 * $se^2 && $se > 0 && $se < 0.2 * $4"
}
if ok so; then
	named so sensor-offset e 0.03
	check diagnose-so-second-record "\"$(fig "$tmp/so.out" holdout_record)\" == \"rig20\""
fi
ok fp && named fp friction-parameters d 6
ok cs && named cs contact-stiffness kt 1e5
if ok rot; then
	named rot quadratic-damping cq 5
	grep -q '^residual_v2: .*amplitude at the end' "$tmp/rot.out" && pass diagnose-rot-words ||
		fail diagnose-rot-words "$(grep '^residual_v2' "$tmp/rot.out")"
fi

# Worker processes: the same table with the candidates fitted in turn
# (jobs=1) and two at a time (jobs=2), and a worker's progress reaches stderr.
for j in 1 2; do
	printf '%s\nrecord rig file=%s noise=%s seed=7\ndiagnose fit=0:0.15 reduce=4 rtol=1e-4 max_runs=6 jobs=%s candidates={detuning-mass quadratic-damping sensor-offset}\n' \
		"$rig" "$tmp/dm.dat" "$noise" $j >"$tmp/jobs$j.bsh"
	"$bin" "$tmp/jobs$j.bsh" 2>"$tmp/jobs$j.err" | grep -v '^wall_s:' >"$tmp/jobs$j.out"
done
if [ -s "$tmp/jobs1.out" ] && cmp -s "$tmp/jobs1.out" "$tmp/jobs2.out" && grep -q '^cause: ' "$tmp/jobs2.out"; then
	pass diagnose-jobs-same-result; else
	fail diagnose-jobs-same-result "$(diff "$tmp/jobs1.out" "$tmp/jobs2.out" | head -n 4 | tr '\n' '|')"; fi
grep -q '^diagnose: quadratic-damping: .* runs' "$tmp/jobs2.err" && pass diagnose-jobs-progress ||
	fail diagnose-jobs-progress "$(tail -n 3 "$tmp/jobs2.err" | tr '\n' '|')"

# Errors: a bad window, an unknown candidate, extend of the core entry.
printf '%s\nrecord rig file=%s\ndiagnose fit=0.2:0.1\n' "$rig" "$tmp/none.dat" >"$tmp/bad.bsh"
"$bin" "$tmp/bad.bsh" >/dev/null 2>"$tmp/bad.err"
if [ $? -ne 0 ] && grep -q "bad.bsh:5:10: .*expected FROM:TO" "$tmp/bad.err"; then pass diagnose-bad-window; else
	fail diagnose-bad-window "$(tr '\n' '|' <"$tmp/bad.err")"; fi
printf '%s\nrecord rig file=%s\ndiagnose candidates={mistuning}\n' "$rig" "$tmp/none.dat" >"$tmp/bad.bsh"
"$bin" "$tmp/bad.bsh" >/dev/null 2>"$tmp/bad.err"
if [ $? -ne 0 ] && grep -q "unknown extension 'mistuning'" "$tmp/bad.err"; then pass diagnose-bad-candidate; else
	fail diagnose-bad-candidate "$(tr '\n' '|' <"$tmp/bad.err")"; fi
printf '%s\nextend friction-parameters\n' "$rig" >"$tmp/bad.bsh"
"$bin" "$tmp/bad.bsh" >/dev/null 2>"$tmp/bad.err"
if [ $? -ne 0 ] && grep -q "not an extension that adds physics" "$tmp/bad.err"; then pass extend-core-refused; else
	fail extend-core-refused "$(tr '\n' '|' <"$tmp/bad.err")"; fi
