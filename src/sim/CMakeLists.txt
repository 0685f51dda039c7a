airet_add_room(sim SOURCES world_loader.cpp simulator.cpp DEPS airet::skills PRIVATE_DEPS yaml-cpp)
