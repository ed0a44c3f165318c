# commands from a pipe: located as <stdin>:LINE:COL
printf "puts ok\nputs [llength {a b}\n" | "$BLADESH"
