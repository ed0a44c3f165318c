# out= into a directory without write permission. As root, permissions do
# not stop writes, so bladesh runs as nobody there; it is copied into a
# temporary directory that nobody can reach (the clone may sit under /root).
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bladesh-ro.XXXXXX") || exit 99
trap 'chmod -R u+w "$tmp"; rm -rf "$tmp"' EXIT
cp "$BLADESH" "$tmp/bladesh"
mkdir "$tmp/ro"
chmod 755 "$tmp" "$tmp/bladesh"
chmod 555 "$tmp/ro"
cd "$tmp" || exit 99
as=""
[ "$(id -u)" = 0 ] && as="setpriv --reuid=nobody --regid=nogroup --clear-groups"
$as ./bladesh -c 'reference
run duration=0.001 quiet=yes out=ro/run.dat
puts never'
rc=$?
ls ro
exit $rc
