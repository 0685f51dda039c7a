# The installed package works from a separate project: install this build into a prefix inside
# the build tree, then configure, build and run a tiny consumer against it (no source paths).
set(_prefix ${CMAKE_BINARY_DIR}/package-test/prefix)
# Sanitized static libraries need the sanitizer runtimes in whatever links them.
set(_consumer_link_flags "")
if(AIRET_SANITIZE)
  set(_consumer_link_flags "-fsanitize=address,undefined")
endif()
add_test(NAME package.install
         COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${_prefix})
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP airet_installed)
add_test(NAME package.consumer
         COMMAND ${CMAKE_COMMAND} -DPREFIX=${_prefix} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DBUILD=${CMAKE_BINARY_DIR}/package-test/consumer -DGENERATOR=${CMAKE_GENERATOR}
                 "-DLINK_FLAGS=${_consumer_link_flags}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/build_consumer.cmake)
set_tests_properties(package.consumer PROPERTIES FIXTURES_REQUIRED airet_installed)
