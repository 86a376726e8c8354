holowalk_library(agent DEPS holowalk::core)
