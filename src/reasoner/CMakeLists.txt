airet_add_room(reasoner SOURCES terms.cpp constraints.cpp evaluate.cpp reasoner.cpp output.cpp
               model_check.cpp
               DEPS airet::knowledge airet::bayes nlohmann_json::nlohmann_json
               PRIVATE_DEPS fmt::fmt)
