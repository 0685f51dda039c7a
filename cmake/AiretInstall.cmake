# `cmake --install`: headers, the room libraries, the `airet` binary, the data under
# <prefix>/share/airet and the CMake package (find_package(airet CONFIG)).
include(CMakePackageConfigHelpers)

set(AIRET_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/airet)
set(AIRET_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/airet)

# airet::airet: every room that is built.
add_library(airet_all INTERFACE)
add_library(airet::airet ALIAS airet_all)
set_target_properties(airet_all PROPERTIES EXPORT_NAME airet)
foreach(room IN LISTS AIRET_BUILT_ROOMS)
  target_link_libraries(airet_all INTERFACE airet_${room})
endforeach()
install(TARGETS airet_all EXPORT airetTargets)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/airet DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/ontology ${PROJECT_SOURCE_DIR}/worlds
                  ${PROJECT_SOURCE_DIR}/trees ${PROJECT_SOURCE_DIR}/scenarios
        DESTINATION ${AIRET_INSTALL_DATADIR})
install(EXPORT airetTargets NAMESPACE airet:: DESTINATION ${AIRET_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/airetConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/airetConfig.cmake
                              INSTALL_DESTINATION ${AIRET_INSTALL_CMAKEDIR}
                              PATH_VARS AIRET_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/airetConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/airetConfig.cmake ${PROJECT_BINARY_DIR}/airetConfigVersion.cmake
        DESTINATION ${AIRET_INSTALL_CMAKEDIR})

# A build tree looks like an installed one to the `airet` binary: <build>/share/airet links to
# the data in the sources, so that the binary finds it beside itself without a compiled-in path.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/airet)
foreach(dir ontology worlds trees scenarios)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${PROJECT_BINARY_DIR}/share/airet/${dir} SYMBOLIC)
endforeach()
