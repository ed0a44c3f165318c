# a script error in -c: status 1, located as -c:LINE:COL
"$BLADESH" -c "set x 1
expr {\$x / 0}"
