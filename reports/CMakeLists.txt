holowalk_library(reports DEPS holowalk::league)
