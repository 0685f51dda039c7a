airet_add_room(skills SOURCES skills.cpp scripted_backend.cpp)
