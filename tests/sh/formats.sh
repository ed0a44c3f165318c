#!/bin/sh
# tests/sh/formats.sh: table in other formats (issue 15): format=csv|tsv|npy
# and by the out= file's extension; a CSV read back by record equals the
# text table; the .npy header and values (read with od, no Python); a CSV
# with a plain first line of names, as pandas writes it, is a record.
bin=$(pwd)/bladesh
tmp=$(mktemp -d "${TMPDIR:-/tmp}/bladesh-fmt.XXXXXX") || { echo "FAIL formats-tmpdir"; exit 1; }
trap 'rm -rf "$tmp"' EXIT
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1: $2"; }
cd "$tmp" || exit 1
run='reference; excite harmonic amplitude=15 frequency=140; run name=a duration=0.002 quiet=yes record={v2 slipB1}'

"$bin" -c "$run; table out=a.txt; table out=a.csv; table out=a.tsv; table format=csv out=b.dat; table out=a.npy
table format=csv" >out 2>err
if [ "$(head -1 a.csv)" = 't/s,v2/m,slipB1/(m/s)' ] && [ "$(head -1 out)" = 't/s,v2/m,slipB1/(m/s)' ] &&
	cmp -s a.csv b.dat && [ "$(head -1 a.txt)" = '# t/s v2/m slipB1/(m/s)' ] &&
	[ "$(tail -n +2 a.csv | tr ',' ' ')" = "$(tail -n +2 a.txt)" ] && [ "$(tail -n +2 a.tsv | tr '\t' ' ')" = "$(tail -n +2 a.txt)" ]; then
	pass formats-csv-tsv-extension
else
	fail formats-csv-tsv-extension "$(head -2 a.csv | tr '\n' '|') $(head -2 a.tsv | tr '\n' '|') $(head -c 200 err)"
fi

# .npy: magic, a header of 128 bytes, 21 rows x 3 float64, row-major; the
# last row's v2 equals the text table's to its 10 digits
size=$(wc -c <a.npy)
magic=$(head -c 6 a.npy | od -An -c | tr -d ' ')
shape=$(head -c 128 a.npy | tail -c 118 | tr -d '\n')
v=$(od -An -t f8 -j $((128 + (20 * 3 + 1) * 8)) -N 8 a.npy | tr -d ' ')
vt=$(tail -1 a.txt | awk '{ print $2 }')
if [ "$magic" = '223NUMPY' ] && [ "$size" = $((128 + 21 * 3 * 8)) ] &&
	echo "$shape" | grep -q "'shape': (21, 3)" && awk -v a="$v" -v b="$vt" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-9 * (b < 0 ? -b : b)) }' &&
	grep -q '^table: npy columns: t/s v2/m slipB1/(m/s)$' err; then
	pass formats-npy
else
	fail formats-npy "size $size magic $magic shape '$shape' v $v text $vt; $(head -c 200 err)"
fi

# a CSV written by table reads back as a record with the same values (to
# the 10 digits written)
"$bin" -c "$run; table out=a.csv; record r file=a.csv; compare record=r run=a" >cmp 2>err
if awk '$1 == "rel_rms_error_v2_percent:" && $2 < 1e-6 { ok = 1 } END { exit !ok }' cmp; then pass formats-csv-roundtrip; else fail formats-csv-roundtrip "$(head -c 300 cmp) $(head -c 300 err)"; fi

# a pandas-style CSV: a plain header line, no '#'
printf 't,v2\n' >p.csv
awk 'BEGIN { for (i = 0; i < 20; i++) printf "%g,%g\n", i * 1e-4, 1e-6 * i }' >>p.csv
"$bin" -c "record p file=p.csv; records" >out 2>err
if grep -q '^p p.csv 20 0 0.0019 10000 ' out; then pass formats-plain-csv-header; else fail formats-plain-csv-header "$(cat out) $(head -c 300 err)"; fi

bad() {
	"$bin" -c "$run; $1" >out 2>err
	if [ $? -ne 0 ] && grep -q -- "$2" err; then pass "$3"; else fail "$3" "$(head -c 300 err)"; fi
}
bad 'table format=npy' "key 'format': format=npy is binary: give a file with out=FILE.npy" formats-bad-npy-stdout
bad 'table format=xls' "key 'format'" formats-bad-format
