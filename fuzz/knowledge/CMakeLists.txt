airet_add_fuzzer(knowledge_loader fuzz_knowledge_loader.cpp DEPS airet::knowledge)
