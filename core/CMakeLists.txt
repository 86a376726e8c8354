holowalk_library(core DEPS fmt::fmt Eigen3::Eigen tomlplusplus::tomlplusplus
  nlohmann_json::nlohmann_json SQLite::SQLite3 Boost::filesystem)
