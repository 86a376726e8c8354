holowalk_library(league DEPS holowalk::params holowalk::exec)
