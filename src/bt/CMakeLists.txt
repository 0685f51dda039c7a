set(_bt_sources types.cpp blackboard.cpp script.cpp node.cpp builtin_nodes.cpp factory.cpp
                xml_writer.cpp loggers.cpp)
set(_bt_private nlohmann_json::nlohmann_json)
# The Groot2 live monitor needs cppzmq; without it the rest of the room is unchanged.
if(cppzmq_FOUND)
  list(APPEND _bt_sources groot2_publisher.cpp)
  list(APPEND _bt_private cppzmq)
endif()
airet_add_room(bt SOURCES ${_bt_sources} DEPS tinyxml2::tinyxml2 PRIVATE_DEPS ${_bt_private})
if(cppzmq_FOUND)
  target_compile_definitions(airet_bt PUBLIC AIRET_BT_HAS_GROOT2=1)
endif()
