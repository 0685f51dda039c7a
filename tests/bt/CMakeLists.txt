airet_add_tests(bt SOURCES test_script.cpp test_blackboard.cpp test_sequence.cpp test_fallback.cpp
                test_parallel.cpp test_decorators.cpp test_loops.cpp test_control_flow.cpp
                test_pre_post_conditions.cpp test_subtree.cpp test_xml_parsing.cpp
                test_custom_nodes.cpp test_loggers.cpp test_groot2.cpp test_cli.cpp
                DEPS airet::bt nlohmann_json::nlohmann_json $<$<BOOL:${cppzmq_FOUND}>:cppzmq>)
