airet_add_fuzzer(knowledge_loader fuzz_knowledge_loader.cpp DEPS airet::knowledge)
# The image decoder is internal to the knowledge room: its header is in src/knowledge.
airet_add_fuzzer(kb_image fuzz_kb_image.cpp DEPS airet::knowledge)
target_include_directories(fuzz_kb_image PRIVATE ${PROJECT_SOURCE_DIR}/src/knowledge)
