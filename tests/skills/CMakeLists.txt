airet_add_tests(skills SOURCES test_skill_interface.cpp test_scripted_backend.cpp DEPS airet::skills)
