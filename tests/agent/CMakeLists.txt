airet_add_tests(agent
  SOURCES test_case_studies.cpp test_scenario_files.cpp test_sweep.cpp test_nodes.cpp test_cli.cpp
  DEPS airet::agent)
