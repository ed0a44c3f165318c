#!/bin/sh
# tests/sanitize/diagnose-dm.sh: make check-sanitize copies it to
# tests/sh/ of its sanitized tree while tests/sh/diagnose.sh is skipped
# there (see the Makefile): that test's first case, under ASan and UBSan.
NAME=diagnose-dm
. tests/shlib.sh
cat >"$tmp/dm.bsh" <<'BSH'
reference blades=2
friction-element pull=10
excite harmonic amplitude=15 frequency=131.65 phase_deg=180 off=0.1
extension detuning-mass dm=0.003 blade=1
run name=truth duration=0.25 dt=2e-4 record={v2} out=dm.dat quiet=yes
extension none
record rig file=dm.dat noise=2e-6 seed=7
diagnose fit=0:0.15 reduce=4 rtol=1e-4 quiet=yes candidates={detuning-mass quadratic-damping sensor-offset}
set before [compare from=0.15 spectrum=no]
extend detuning-mass
set after [compare from=0.15 spectrum=no]
puts "heldout_before_m: $before"
puts "heldout_after_m: $after"
BSH
(cd "$tmp" && "$bin" dm.bsh >dm.out 2>dm.err)
rc=$?
o=$tmp/dm.out
if [ $rc = 0 ]; then
	dm=$(fig "$o" best_dm) se=$(fig "$o" best_dm_se)
	check diagnose-dm-named "\"$(fig "$o" cause)\" == \"detuning-mass\""
	check diagnose-dm-within-3se "($dm - 0.003)^2 <= 9 * $se^2 && $se > 0 && $se < 0.0003"
	check extend-dm-heldout "$(fig "$o" heldout_after_m) < 1.3 * 2e-6 && $(fig "$o" heldout_before_m) > 5 * $(fig "$o" heldout_after_m)"
else
	fail diagnose-dm "exit status $rc: $(tail -n 5 "$tmp/dm.err" | tr '\n' '|')"
fi
