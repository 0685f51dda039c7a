set(_bt_sources types.cpp blackboard.cpp script.cpp node.cpp builtin_nodes.cpp factory.cpp
                xml_writer.cpp loggers.cpp)
airet_add_room(bt SOURCES ${_bt_sources} DEPS tinyxml2::tinyxml2
               PRIVATE_DEPS nlohmann_json::nlohmann_json)
