#!/bin/sh
# tests/sh/keys.sh: the keys help shows are the keys the commands take.
# For every command whose `help` lists Keys:, the names there must be the
# valid keys of the parse error its handler gives for an unknown key (the
# handler's own word, a path apart from help); for extension and extend,
# whose keys depend on the entry, the names must be the parameters that
# `extensions` prints for the catalogue (every entry for extension, those
# that add physics and base for extend). Completion must offer the same
# names (a unit test checks completion itself).

NAME=keys
. tests/shlib.sh

# help_keys CMD: the key names of help CMD's Keys: list, one per line.
help_keys() {
	"$bin" -c "help {$1}" 2>/dev/null | awk '/^Keys:$/ { on = 1; next } on && /^  [^ ]/ { sub(/=.*/, "", $1); print $1 }'
}

"$bin" -c help >"$tmp/list" 2>/dev/null
awk '/^  [^ ]/ { print $1 }' "$tmp/list" >"$tmp/names"
n=0
bad=""
while IFS= read -r cmd; do
	case $cmd in extension|extend) continue ;; esac
	help_keys "$cmd" >"$tmp/help.keys"
	[ -s "$tmp/help.keys" ] || continue
	n=$((n + 1))
	# An unknown key: the handler reports it with its valid keys. A model
	# first, since some commands need one before they parse.
	"$bin" -c "reference; {$cmd} zz_no_such_key=1" 2>"$tmp/err" >/dev/null
	sed -n 's/.*; valid keys: \([^;]*\).*/\1/p' "$tmp/err" | head -n 1 | tr -d ' ' | tr ',' '\n' >"$tmp/parse.keys"
	if ! cmp -s "$tmp/help.keys" "$tmp/parse.keys"; then
		bad="$bad $cmd"
	fi
done <"$tmp/names"
if [ "$n" -lt 20 ]; then
	fail keys-help-parse "only $n commands list keys"
elif [ -z "$bad" ]; then
	pass keys-help-parse
else
	fail keys-help-parse "help and the handler differ for:$bad"
fi

# The catalogue as extensions prints it: "NAME: on|off|base model: ..." and
# "  key=value ..." lines.
"$bin" -c "reference; extensions" >"$tmp/cat" 2>/dev/null
awk '/^[^ ]/ { core = ($2 == "base") } /^  / { sub(/=.*/, "", $1); print $1 }' "$tmp/cat" | awk '!seen[$0]++' >"$tmp/all"
awk '/^[^ ]/ { core = ($2 == "base") } /^  / && !core { sub(/=.*/, "", $1); print $1 }' "$tmp/cat" | awk '!seen[$0]++' >"$tmp/phys"
echo base >>"$tmp/phys"
help_keys extension >"$tmp/ext.keys"
help_keys extend >"$tmp/extend.keys"
if [ -s "$tmp/all" ] && cmp -s "$tmp/all" "$tmp/ext.keys"; then
	pass keys-extension-catalogue
else
	fail keys-extension-catalogue "help extension: $(tr '\n' ' ' <"$tmp/ext.keys"), the catalogue: $(tr '\n' ' ' <"$tmp/all")"
fi
if [ "$(wc -l <"$tmp/phys")" -gt 1 ] && cmp -s "$tmp/phys" "$tmp/extend.keys"; then
	pass keys-extend-catalogue
else
	fail keys-extend-catalogue "help extend: $(tr '\n' ' ' <"$tmp/extend.keys"), the catalogue: $(tr '\n' ' ' <"$tmp/phys")"
fi
