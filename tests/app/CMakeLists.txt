airet_add_tests(app SOURCES test_cli.cpp)
