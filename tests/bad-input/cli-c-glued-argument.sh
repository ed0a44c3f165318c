"$BLADESH" -cputs
