#!/bin/sh
# tests/sh/build.sh: configure's options and make install with DESTDIR.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bladesh-build.XXXXXX") || { echo "FAIL build-tmpdir"; exit 1; }
trap 'rm -rf "$tmp"' EXIT
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1: $2"; }

if ./configure --help >"$tmp/out" 2>&1 && grep -q -- '--install-deps' "$tmp/out" && grep -q -- '--enable-sanitizers' "$tmp/out"; then
	pass configure-help
else
	fail configure-help "no usage text naming the options"
fi
./configure --no-such-option >"$tmp/out" 2>&1
rc=$?
if [ $rc = 2 ] && grep -q "unknown option '--no-such-option'" "$tmp/out"; then
	pass configure-unknown-option
else
	fail configure-unknown-option "status $rc: $(head -n 2 "$tmp/out" | tr '\n' '|')"
fi
if make -s install DESTDIR="$tmp/root" PREFIX=/opt/bl >"$tmp/out" 2>&1 &&
	[ -x "$tmp/root/opt/bl/bin/bladesh" ] && [ -f "$tmp/root/opt/bl/share/man/man1/bladesh.1" ] &&
	[ -f "$tmp/root/opt/bl/share/man/man7/bladesh.7" ] && [ -f "$tmp/root/opt/bl/share/man/man7/bladesh-model.7" ]; then
	pass install-destdir
else
	fail install-destdir "$(tail -n 3 "$tmp/out" | tr '\n' '|')"
fi
if [ "$("$tmp/root/opt/bl/bin/bladesh" --version 2>&1)" = "bladesh 0.1.0" ]; then
	pass installed-binary-runs
else
	fail installed-binary-runs "--version of the installed binary"
fi
