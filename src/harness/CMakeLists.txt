airet_add_room(harness
  SOURCES mission.cpp scenario.cpp sweep.cpp demo.cpp world_check.cpp generated_missions.cpp
  DEPS airet::agent airet::sim nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt yaml-cpp)
