# Every test_*.cpp here is part of the knowledge room's test suite (one file per feature).
file(GLOB _knowledge_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
airet_add_tests(knowledge SOURCES ${_knowledge_tests} DEPS airet::knowledge airet::testkit)
