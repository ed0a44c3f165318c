"$BLADESH" a-directory.dat
