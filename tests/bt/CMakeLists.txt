airet_add_tests(bt SOURCES test_script.cpp test_blackboard.cpp test_sequence.cpp test_fallback.cpp
                test_parallel.cpp test_decorators.cpp test_loops.cpp test_control_flow.cpp
                test_pre_post_conditions.cpp test_subtree.cpp test_xml_parsing.cpp
                test_custom_nodes.cpp test_loggers.cpp test_groot2.cpp test_cli.cpp
                test_load_bounds.cpp test_load_errors.cpp test_btcpp_loading.cpp
                test_script_numbers.cpp test_set_blackboard.cpp test_reactive_memory.cpp
                test_switch_types.cpp test_loop_string_queue.cpp test_try_catch_halt.cpp
                test_max_ticks.cpp test_blackboard_dump.cpp test_groot2_blackboard.cpp
                test_groot2_recording.cpp test_groot2_breakpoints.cpp test_groot2_bind.cpp
                test_subtree_fullpath.cpp test_tree_nodes_model.cpp test_threads.cpp
                DEPS airet::bt nlohmann_json::nlohmann_json $<$<BOOL:${cppzmq_FOUND}>:cppzmq>)
