#!/bin/sh
# tests/sh/readerr.sh: the record and force-table readers on files they
# cannot read: no permission (as root, the check runs as nobody through
# setpriv, since root reads any file), a directory, and a file changed while
# it is read (build/tests/readerr-hook changes it after the last line).
NAME=readerr
. tests/shlib.sh
top=$(pwd)
make -s build/tests/readerr-hook >"$tmp/make.log" 2>&1 || { fail readerr-build "$(tail -n 3 "$tmp/make.log")"; exit 1; }
hook=$top/build/tests/readerr-hook

# expect NAME FILE WANT CMD...: the command fails and FILE holds WANT
expect() {
	n=$1 f=$2 want=$3
	shift 3
	"$@" >"$f" 2>&1 && { fail "$n" "succeeded: $(head -n 1 "$f")"; return; }
	if grep -qF -- "$want" "$f"; then pass "$n"; else fail "$n" "want '$want', got: $(head -n 1 "$f")"; fi
}

cd "$tmp" || exit 1
chmod 755 "$tmp"
cp "$top/tests/golden/rec_ok.dat" rec.dat
printf '0 0\n0.001 1\n0.002 0\n' >tab.dat
chmod 000 rec.dat tab.dat
record="reference; record rig file=$tmp/rec.dat map={v_shroud2 v2}"
table="reference; excite table file=$tmp/tab.dat"
if [ "$(id -u)" = 0 ]; then
	if command -v setpriv >/dev/null 2>&1 && setpriv --reuid=nobody --regid=nogroup --clear-groups true 2>/dev/null; then
		as="setpriv --reuid=nobody --regid=nogroup --clear-groups"
	else
		as=""
		echo "readerr: root without setpriv: the permission checks are skipped" >&2
	fi
else
	as="env"
fi
if [ -n "$as" ]; then
	# shellcheck disable=SC2086
	expect record-no-permission out "$tmp/rec.dat: cannot read: Permission denied" $as "$bin" -c "$record"
	# shellcheck disable=SC2086
	expect table-no-permission out "cannot read '$tmp/tab.dat': Permission denied" $as "$bin" -c "$table"
fi
chmod 644 rec.dat tab.dat

mkdir dir.dat
expect record-directory out "dir.dat: cannot read: Is a directory" "$bin" -c "reference; record rig file=dir.dat map={v_shroud2 v2}"
expect table-directory out "cannot read 'dir.dat': Is a directory" "$bin" -c "reference; excite table file=dir.dat"

cp rec.dat rec0.dat
cp tab.dat tab0.dat
for m in append truncate replace touch; do
	case $m in
	append) why="it became longer" ;;
	truncate) why="it became shorter" ;;
	replace) why="it was replaced by another file" ;;
	touch) why="it was written to" ;;
	esac
	cp rec0.dat rec.dat
	cp tab0.dat tab.dat
	expect "record-changed-$m" out "rec.dat:102: the file changed while it was being read ($why)" "$hook" record rec.dat $m
	expect "table-changed-$m" out "tab.dat:3: the file changed while it was being read ($why)" "$hook" table tab.dat $m
done
cp rec0.dat rec.dat
cp tab0.dat tab.dat
if "$hook" record rec.dat none >out 2>&1 && "$hook" table tab.dat none >>out 2>&1; then
	pass unchanged-files-read
else
	fail unchanged-files-read "$(head -n 2 out)"
fi
