airet_add_room(skills SOURCES skills.cpp)
