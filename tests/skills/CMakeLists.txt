airet_add_tests(skills SOURCES test_skill_interface.cpp DEPS airet::skills)
