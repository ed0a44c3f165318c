"$BLADESH" --help commands
