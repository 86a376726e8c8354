holowalk_library(serve DEPS holowalk::simspark holowalk::referee)
