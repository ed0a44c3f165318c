printf "puts \"\\377\"\n" | "$BLADESH" -
