airet_add_room(inference
  SOURCES maths.cpp model.cpp inference.cpp control.cpp learning.cpp mmp.cpp agent.cpp io.cpp
          baseline_aip.cpp action_selection.cpp templates.cpp habit_sweep.cpp benchmarks.cpp
  DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)
