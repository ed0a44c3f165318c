# table out= into a read-only directory leaves nothing behind (no temporary
# file, no half-written table); as root it runs as nobody (see file-out-read-only.sh).
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bladesh-ro.XXXXXX") || exit 99
trap 'chmod -R u+w "$tmp"; rm -rf "$tmp"' EXIT
cp "$BLADESH" "$tmp/bladesh"
mkdir "$tmp/ro"
echo old > "$tmp/ro/v.dat"
chmod 755 "$tmp" "$tmp/bladesh"
chmod 444 "$tmp/ro/v.dat"
chmod 555 "$tmp/ro"
cd "$tmp" || exit 99
as=""
[ "$(id -u)" = 0 ] && as="setpriv --reuid=nobody --regid=nogroup --clear-groups"
$as ./bladesh -c 'reference
run duration=0.001 quiet=yes
table out=ro/v.dat'
rc=$?
ls ro
cat ro/v.dat
exit $rc
