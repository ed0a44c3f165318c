"$BLADESH" ""
