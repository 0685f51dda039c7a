airet_add_tests(inference
  SOURCES test_maths.cpp test_golden_thesis.cpp test_state_inference.cpp test_policies_efe.cpp
          test_action_choice.cpp test_learning.cpp test_model_validation.cpp test_cli_aif.cpp
          test_baseline_aip.cpp test_baseline_traces.cpp test_airet_selector.cpp test_mmp.cpp
  DEPS airet::inference)
