# Boost.Process (through Boost.Filesystem) runs gnuplot for the figures.
holowalk_library(reports DEPS holowalk::league Boost::filesystem)

# The replay viewer page's assets, embedded in the executable at build time (holowalk view works
# from the built tree with nothing beside it). three.js comes from npm (reports/viewer/
# package-lock.json), installed by scripts/setup.
set(viewer_dir ${CMAKE_CURRENT_SOURCE_DIR}/viewer)
set(viewer_assets
  kViewerHtml=${viewer_dir}/viewer.html
  kViewerCss=${viewer_dir}/viewer.css
  kViewerJs=${viewer_dir}/viewer.js
  kThreeJs=${viewer_dir}/node_modules/three/build/three.min.js
  kThreeLicense=${viewer_dir}/node_modules/three/LICENSE)
set(viewer_files)
foreach(asset ${viewer_assets})
  string(REGEX REPLACE "^[A-Za-z0-9_]+=" "" path "${asset}")
  list(APPEND viewer_files ${path})
endforeach()
set(viewer_cpp ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp)
add_custom_command(OUTPUT ${viewer_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${viewer_cpp} -DNAMESPACE=reports
    "-DASSETS=${viewer_assets}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  DEPENDS ${viewer_files} ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  COMMENT "Embedding the replay viewer's assets"
  VERBATIM)
target_sources(holowalk_reports PRIVATE ${viewer_cpp})
