#!/bin/sh
# figures.sh: make figures. Runs scripts/figures.bsh, then draws the mode
# shapes with gnuplot. Every picture is written under a temporary name first.
set -eu
dir=${1:-figures}
command -v gnuplot >/dev/null 2>&1 || { echo "make figures: gnuplot is not installed (Debian package gnuplot-nox)" >&2; exit 1; }
mkdir -p "$dir"
./bladesh scripts/figures.bsh "$dir"
tmp="$dir/fig12-mode-shapes.png.tmp$$"
# legend titles from the modes table: "mode 1: 131.65 Hz, bending"
titles=$(awk '!/^#/ { printf "mode %d: %.2f Hz, %s;", $1, $2, $4 }' "$dir/modes.dat")
gnuplot <<GP
set terminal pngcairo size 1000,600
set output "$tmp"
set title "Mode shapes of the reference blade at rest: v of bending modes, phi of torsion modes"
set xlabel "x, distance from the root (m)"
set ylabel "normalized v or phi (1)"
set grid
set key outside bottom center horizontal
titles = "$titles"
t(j) = (s = titles, p = 1, i = 1, ttl(s, j))
ttl(s, j) = j <= 1 ? s[1:strstrt(s, ";") - 1] : ttl(s[strstrt(s, ";") + 1:], j - 1)
plot for [j=1:4] "$dir/mode-shapes.dat" using 1:(column(j+1)) with lines lw 2 title ttl(titles, j)
unset output
GP
mv "$tmp" "$dir/fig12-mode-shapes.png"
echo "make figures: wrote $(ls "$dir"/*.png | wc -l) pictures in $dir" >&2
