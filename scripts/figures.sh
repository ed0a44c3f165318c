#!/bin/sh
# figures.sh: make figures. Runs scripts/figures.bsh, then draws the mode
# shapes with gnuplot. Every picture is written under a temporary name first.
set -eu
dir=${1:-figures}
command -v gnuplot >/dev/null 2>&1 || { echo "make figures: gnuplot is not installed (Debian package gnuplot-nox)" >&2; exit 1; }
mkdir -p "$dir"
./bladesh scripts/figures.bsh "$dir"
tmp="$dir/fig12-mode-shapes.png.tmp$$"
gnuplot <<GP
set terminal pngcairo size 1000,600
set output "$tmp"
set title "Mode shapes of the reference blade at rest (v, torsion phi for torsion modes)"
set xlabel "x, distance from the root (m)"
set ylabel "normalized displacement (1)"
set grid
set key outside bottom center horizontal
f(c) = word(system("awk 'NR==FNR && !/^#/ {print \$2\"Hz-\"\$4}' $dir/modes.dat | tr '\\\\n' ' '"), c)
plot for [j=1:4] "$dir/mode-shapes.dat" using 2:(column(3*j) != 0 || column(3*j+2) == 0 ? column(3*j) : column(3*j+2)) with linespoints title sprintf("mode %d: %s", j, f(j))
unset output
GP
mv "$tmp" "$dir/fig12-mode-shapes.png"
rm -f "$dir/modes.dat.tmp"* 2>/dev/null || true
echo "make figures: wrote $(ls "$dir"/*.png | wc -l) pictures in $dir" >&2
