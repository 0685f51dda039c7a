airet_add_tests(reasoner
  SOURCES test_golden_cases.cpp test_constraints.cpp test_network.cpp test_faults_and_cache.cpp
          test_learning.cpp test_output.cpp test_cli_reason.cpp test_refusals.cpp
          test_world_agreement.cpp test_randomised.cpp test_cache_random_updates.cpp
          test_model_check.cpp test_more_components.cpp
  DEPS airet::reasoner airet::knowledge airet::bayes airet::sim airet::testkit fmt::fmt)  # fmt: test_randomised
