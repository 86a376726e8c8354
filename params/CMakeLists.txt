holowalk_library(params DEPS holowalk::protocols holowalk::exec)
# The shipped params files (sets, agents, tasks, courses) are found in this folder at run time,
# unless $HOLOWALK_PARAMS_DIR names another copy (params/lookup.h). Only lookup.cpp sees the path.
set_source_files_properties(lookup.cpp PROPERTIES
  COMPILE_DEFINITIONS "HOLOWALK_PARAMS_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}\"")
