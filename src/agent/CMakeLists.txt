airet_add_room(agent
  SOURCES context.cpp robot.cpp selector.cpp strategy.cpp priors.cpp desire_domain.cpp nodes.cpp
          agent.cpp port_check.cpp hand_and_slots.cpp retry.cpp
  DEPS airet::knowledge airet::reasoner airet::inference airet::bt airet::skills
       nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt)
