# `cmake --install`: the libraries, their headers under include/ppcbed/ (the include root, so an
# installed header includes the others as in the tree), the video module, the ppcbed program,
# and a package config: find_package(ppcbed) → ppcbed::ppcbed (tests/consumer builds against it).
include(CMakePackageConfigHelpers)

get_property(ppcbed_libraries GLOBAL PROPERTY PPCBED_LIBRARIES)
install(TARGETS ${ppcbed_libraries} ppcbed_library EXPORT ppcbedTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ppcbed)
install(DIRECTORY src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ppcbed FILES_MATCHING PATTERN "*.h"
        PATTERN "cli" EXCLUDE)
if(PPCBED_WITH_VIDEO)
  install(TARGETS ppcbed_videoio LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/ppcbed)
endif()
if(PPCBED_WITH_CLI)
  install(TARGETS ppcbed RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(EXPORT ppcbedTargets NAMESPACE ppcbed:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ppcbed)
configure_package_config_file(cmake/ppcbedConfig.cmake.in ${PROJECT_BINARY_DIR}/ppcbedConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ppcbed)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ppcbedConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ppcbedConfig.cmake ${PROJECT_BINARY_DIR}/ppcbedConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ppcbed)
