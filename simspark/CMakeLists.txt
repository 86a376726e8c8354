holowalk_library(simspark DEPS holowalk::agent holowalk::core)
