#!/bin/sh
# tests/sh/man.sh: the manual pages. All three (bladesh.1, bladesh.7 and
# bladesh-model.7, the model) pass mandoc's lint; bladesh.7 is
# what man/gen.sh makes from the current help texts (no drift); every
# command that `help` lists has its section; and for every command the text
# of its section, as mandoc renders it, is the text `help CMD` prints (after
# whitespace is normalised). Run from the top directory.

bin=./bladesh
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bladesh-man.XXXXXX") || { echo "FAIL man-tmpdir: mktemp"; exit 1; }
trap 'rm -rf "$tmp"' EXIT

pass() { echo "PASS $1"; }
fail() { echo "FAIL $1: $2"; }
oneline() { tr '\n' '|' | cut -c1-400; }

for page in man/bladesh.1 man/bladesh.7 man/bladesh-model.7; do
	name=man-lint-${page##*.}
	if [ ! -f "$page" ]; then
		fail "$name" "$page is missing"
	elif mandoc -Tlint -Wwarning "$page" >"$tmp/lint" 2>&1 && [ ! -s "$tmp/lint" ]; then
		pass "$name"
	else
		fail "$name" "$(oneline <"$tmp/lint")"
	fi
done

if [ ! -x "$bin" ]; then
	fail man-binary "no $bin (build it first)"
	exit 1
fi

if ! sh man/gen.sh "$tmp/bladesh.7" 2>"$tmp/gen.err"; then
	fail man-drift "man/gen.sh failed: $(oneline <"$tmp/gen.err")"
elif cmp -s "$tmp/bladesh.7" man/bladesh.7; then
	pass man-drift
else
	fail man-drift "man/bladesh.7 is stale: run make man"
fi

# Every command of `help` has a .Ss in bladesh.7.
"$bin" -c help >"$tmp/list" 2>"$tmp/list.err" || fail man-help-list "help failed: $(oneline <"$tmp/list.err")"
awk '/^  [^ ]/ { print $1 }' "$tmp/list" >"$tmp/names"
missing=""
while IFS= read -r cmd; do
	grep -qxF ".Ss \\&$cmd" man/bladesh.7 || missing="$missing $cmd"
done <"$tmp/names"
if [ ! -s "$tmp/names" ]; then
	fail man-all-commands "help listed no commands"
elif [ -z "$missing" ]; then
	pass man-all-commands
else
	fail man-all-commands "not in man/bladesh.7:$missing"
fi

# Rendered text: overstrikes removed, Unicode hyphens and minus signs back
# to '-', a word that a line break split at its hyphen joined again,
# whitespace collapsed.
mandoc -Tutf8 -O width=1000 man/bladesh.7 |
	perl -CSD -0pe 's/.\x08//g; s/[\x{2010}\x{2011}\x{2212}]/-/g; s/(\w)-\n +(\w)/$1-$2/g' >"$tmp/rendered"
norm() { tr -s ' \t\n' '   ' | sed 's/^ //; s/ $//'; }

# section NAME: the lines under the subsection heading NAME (indented by 3)
# up to the next heading (indented by 3 or less).
section() {
	awk -v want="   $1" '
		on && length($0) > 0 { match($0, /^ */); if (RLENGTH <= 3) exit }
		on { print }
		$0 == want { on = 1 }
	' "$tmp/rendered"
}

while IFS= read -r cmd; do
	section "$cmd" | norm >"$tmp/man.txt"
	"$bin" -c "help {$cmd}" 2>/dev/null | norm >"$tmp/help.txt"
	if [ ! -s "$tmp/help.txt" ]; then
		fail "man-text-$cmd" "help $cmd printed nothing"
	elif cmp -s "$tmp/man.txt" "$tmp/help.txt"; then
		pass "man-text-$cmd"
	else
		fail "man-text-$cmd" "bladesh.7 says '$(cut -c1-150 "$tmp/man.txt")', help says '$(cut -c1-150 "$tmp/help.txt")'"
	fi
done <"$tmp/names"
