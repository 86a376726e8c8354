# Writes the version source file (app/version.cpp.in -> OUTPUT) with the git revision of the
# source tree *now*. Run at build time by the holowalk_version target (app/CMakeLists.txt), so a
# build directory that is not reconfigured still reports the revision it was built from:
#
#   cmake -DSOURCE_DIR=<repo> -DTEMPLATE=<version.cpp.in> -DOUTPUT=<version.cpp>
#         -DPROJECT_VERSION=<x.y.z> [-DGIT_EXECUTABLE=<git>] -P cmake/version.cmake
#
# The revision is `git rev-parse --short=12 HEAD`, with "-dirty" appended when tracked files
# differ from HEAD (`git status --porcelain --untracked-files=no` is non-empty), and "unknown"
# when there is no git or no .git (a source tarball). OUTPUT is rewritten only when its content
# changes (configure_file keeps an unchanged file untouched), so an unchanged revision
# recompiles nothing.

foreach(var SOURCE_DIR TEMPLATE OUTPUT PROJECT_VERSION)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "cmake/version.cmake: -D${var}=... is required")
  endif()
endforeach()

set(HOLOWALK_GIT_REVISION "unknown")
if(GIT_EXECUTABLE AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" rev-parse --short=12 HEAD
    WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rev_result OUTPUT_VARIABLE rev
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(rev_result EQUAL 0 AND rev)
    set(HOLOWALK_GIT_REVISION "${rev}")
    # --no-optional-locks: a build must not take the index lock (or rewrite the index's stat
    # cache) under someone's concurrent git command in the same tree.
    execute_process(COMMAND "${GIT_EXECUTABLE}" --no-optional-locks status --porcelain
        --untracked-files=no
      WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE status_result OUTPUT_VARIABLE changes
      OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(NOT status_result EQUAL 0 OR changes)
      # A status that cannot be read does not vouch for a clean tree.
      string(APPEND HOLOWALK_GIT_REVISION "-dirty")
    endif()
  endif()
endif()

configure_file("${TEMPLATE}" "${OUTPUT}" @ONLY)
