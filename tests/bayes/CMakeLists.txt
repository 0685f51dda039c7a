airet_add_tests(bayes SOURCES test_network.cpp test_inference.cpp test_learning.cpp DEPS airet::bayes)
