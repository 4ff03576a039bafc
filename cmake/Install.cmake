# `cmake --install` puts the headers, the two libraries, the shaders and a CMake package under the prefix, so
# that other programs can use find_package(texgraph) and link texgraph::engine (the device) or texgraph::core
# (what needs no device, and no Vulkan headers).
include(CMakePackageConfigHelpers)
set(TEXGRAPH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/texgraph)

install(TARGETS texgraph_core texgraph_engine EXPORT texgraphTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY engine/include/texgraph DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The core finds its shaders at <libdir>/../share/texgraph/shaders relative to its own library file.
install(DIRECTORY shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/texgraph/shaders)
install(EXPORT texgraphTargets NAMESPACE texgraph:: DESTINATION ${TEXGRAPH_CMAKE_DIR})

configure_package_config_file(cmake/texgraphConfig.cmake.in ${PROJECT_BINARY_DIR}/texgraphConfig.cmake
                              INSTALL_DESTINATION ${TEXGRAPH_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/texgraphConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/texgraphConfig.cmake ${PROJECT_BINARY_DIR}/texgraphConfigVersion.cmake
        DESTINATION ${TEXGRAPH_CMAKE_DIR})
