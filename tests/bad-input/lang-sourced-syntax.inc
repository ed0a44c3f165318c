puts "sourced
