"$BLADESH" --c "puts a"
