airet_add_room(bayes SOURCES network.cpp inference.cpp learning.cpp PRIVATE_DEPS fmt::fmt)
