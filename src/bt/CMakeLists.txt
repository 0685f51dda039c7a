# One file per built-in node, grouped as in BehaviorTree.CPP (controls/, decorators/, actions/).
set(_bt_nodes
    controls/short_circuit_node.cpp controls/sequence_with_memory_node.cpp
    controls/reactive_node.cpp controls/parallel_node.cpp controls/parallel_all_node.cpp
    controls/if_then_else_node.cpp controls/while_do_else_node.cpp controls/switch_node.cpp
    controls/try_catch_node.cpp
    decorators/inverter_node.cpp decorators/force_node.cpp decorators/retry_node.cpp
    decorators/repeat_node.cpp decorators/keep_running_until_failure_node.cpp
    decorators/timeout_node.cpp decorators/delay_node.cpp decorators/run_once_node.cpp
    decorators/precondition_node.cpp decorators/entry_updated_node.cpp
    decorators/subtree_node.cpp
    actions/script_node.cpp actions/set_blackboard_node.cpp actions/unset_blackboard_node.cpp
    actions/was_entry_updated_node.cpp)
set(_bt_sources types.cpp blackboard.cpp script.cpp node.cpp builtin_nodes.cpp ${_bt_nodes}
                factory.cpp xml_writer.cpp loggers.cpp)
set(_bt_private nlohmann_json::nlohmann_json)
# The Groot2 live monitor needs cppzmq; without it the rest of the room is unchanged.
if(cppzmq_FOUND)
  list(APPEND _bt_sources groot2_publisher.cpp)
  list(APPEND _bt_private airet_deferred_zmq)  # cppzmq; libzmq loaded on first use
endif()
airet_add_room(bt SOURCES ${_bt_sources} DEPS tinyxml2::tinyxml2 PRIVATE_DEPS ${_bt_private})
if(cppzmq_FOUND)
  target_compile_definitions(airet_bt PUBLIC AIRET_BT_HAS_GROOT2=1)
endif()
