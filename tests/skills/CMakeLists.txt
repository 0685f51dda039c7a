airet_add_tests(skills SOURCES test_skill_interface.cpp test_scripted_backend.cpp test_vocabulary.cpp
                test_skill_text.cpp
                DEPS airet::skills nlohmann_json::nlohmann_json)
