airet_add_room(agent
  SOURCES context.cpp priors.cpp desire_domain.cpp nodes.cpp mission.cpp scenario.cpp sweep.cpp demo.cpp
  DEPS airet::knowledge airet::reasoner airet::inference airet::bt airet::skills airet::sim
       nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt yaml-cpp)
