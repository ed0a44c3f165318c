proc check {x} {
    if {$x > 10} { error "too big: $x" }
    return $x
}
puts "loaded"
check 99
