holowalk_library(referee DEPS holowalk::agent PkgConfig::ODE ZLIB::ZLIB)
