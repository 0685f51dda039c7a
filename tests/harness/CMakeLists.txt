airet_add_tests(harness
  SOURCES test_case_studies.cpp test_scenario_files.cpp test_scenario_bounds.cpp test_sweep.cpp test_missions.cpp test_cli.cpp test_generated_missions.cpp
  DEPS airet::harness)
