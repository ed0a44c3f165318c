#!/bin/sh
# tests/sh/files.sh: output files are atomic. A run killed (SIGKILL) while it
# computes the table it will write leaves the old file whole under the final
# name; a finished write replaces it completely.
bin=$(pwd)/bladesh
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bladesh-files.XXXXXX") || { echo "FAIL files-tmpdir"; exit 1; }
trap 'rm -rf "$tmp"' EXIT
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1: $2"; }

echo "old contents" >"$tmp/x.dat"
"$bin" -c "reference; speed rpm=263.3; excite harmonic amplitude=15 frequency=131.65
run duration=100 dt=1e-5 record={v1 v2 slipA1 slipB1} out=$tmp/x.dat" >/dev/null 2>&1 &
pid=$!
# wait until the temporary file beside x.dat exists, then kill
n=0
while [ $n -lt 100 ] && ! ls "$tmp"/x.dat.tmp.* >/dev/null 2>&1; do sleep 0.05; n=$((n + 1)); done
sleep 0.5
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
if [ "$(cat "$tmp/x.dat")" = "old contents" ]; then
	pass killed-run-leaves-old-file
else
	fail killed-run-leaves-old-file "x.dat now holds: $(head -c 80 "$tmp/x.dat")"
fi
rm -f "$tmp"/x.dat.tmp.*

"$bin" -c "reference; run duration=0.01 record=v1 quiet=yes out=$tmp/x.dat" >/dev/null 2>"$tmp/err"
lines=$(grep -vc '^#' "$tmp/x.dat")
if [ "$lines" = 101 ] && head -n 1 "$tmp/x.dat" | grep -q '^# t/s v1/m$'; then
	pass finished-write-replaces
else
	fail finished-write-replaces "$lines data lines; $(head -n 1 "$tmp/x.dat")"
fi
if ls "$tmp"/*.tmp.* >/dev/null 2>&1; then
	fail no-temporary-left "$(ls "$tmp")"
else
	pass no-temporary-left
fi

# An unwritable place (a path under a regular file: refused even for root)
# is reported before the run, naming the file, and nothing is created.
"$bin" -c "reference; run duration=0.01 quiet=yes out=$tmp/x.dat/y.dat" >/dev/null 2>"$tmp/err2"
rc=$?
if [ $rc = 1 ] && grep -q "cannot write '$tmp/x.dat/y.dat'" "$tmp/err2"; then
	pass unwritable-path-reported
else
	fail unwritable-path-reported "status $rc: $(head -n 1 "$tmp/err2")"
fi
