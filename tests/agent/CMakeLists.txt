airet_add_tests(agent SOURCES test_scripted_agent.cpp test_hands_and_retries.cpp DEPS airet::agent)
