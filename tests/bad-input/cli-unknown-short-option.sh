"$BLADESH" -x script.bsh
