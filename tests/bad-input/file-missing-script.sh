"$BLADESH" no-such-script.bsh first second
