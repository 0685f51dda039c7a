airet_add_tests(sim
  SOURCES test_world_loader.cpp test_world_bounds.cpp test_pick_rules.cpp test_skills_motion.cpp test_faults.cpp
          test_perception.cpp test_airlab_cases.cpp test_determinism.cpp test_sim_cli.cpp
  DEPS airet::sim)
