# Shared plumbing with no domain knowledge and no back-end: errors, field lists, seeds and
# hashing, statistics, text, the SQLite wrapper.
holowalk_library(core DEPS fmt::fmt Eigen3::Eigen tomlplusplus::tomlplusplus
  nlohmann_json::nlohmann_json SQLite::SQLite3)
