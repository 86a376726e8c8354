# Boost.Process (through Boost.Filesystem) runs gnuplot for the figures.
holowalk_library(reports DEPS holowalk::league Boost::filesystem)
