airet_add_tests(agent SOURCES test_scripted_agent.cpp DEPS airet::agent)
