airet_add_fuzzer(bt_xml fuzz_bt_xml.cpp DEPS airet::bt)
airet_add_fuzzer(bt_script fuzz_bt_script.cpp DEPS airet::bt)
