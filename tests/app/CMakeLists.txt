airet_add_tests(app SOURCES test_cli.cpp test_json_errors.cpp)
