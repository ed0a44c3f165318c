"$BLADESH" --version now
