proc helper {} {
    expr {1 / 0}
}
