# A project of its own that uses an installed Airet: find_package, link one room, run.
cmake_minimum_required(VERSION 3.25)
project(airet_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(airet 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE airet::reasoner)
target_compile_definitions(consumer PRIVATE AIRET_DATA="${AIRET_DATA_DIR}")
