# Every test_*.cpp here is part of the knowledge room's test suite (one file per feature).
file(GLOB _knowledge_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
airet_add_tests(knowledge SOURCES ${_knowledge_tests} DEPS airet::knowledge airet::testkit)
# test_image_cache.cpp also tests the image decoder itself (src/knowledge/image.hpp).
target_include_directories(test_knowledge PRIVATE ${PROJECT_SOURCE_DIR}/src/knowledge)
