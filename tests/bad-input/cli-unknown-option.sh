"$BLADESH" --frobnicate
