"$BLADESH" -c
