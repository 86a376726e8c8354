holowalk_library(params DEPS holowalk::referee)
