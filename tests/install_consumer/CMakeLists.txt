# `cmake --install`, then find_package(texgraph) from a separate project: the engine as a library.
list(JOIN TEXGRAPH_SANITIZER_FLAGS " " sanitizer_flags)
add_test(NAME InstalledPackage.BuildsAndRendersTheReadmeProgram
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DAPP_DIR=${CMAKE_CURRENT_SOURCE_DIR}/app
                 -DWORK_DIR=${PROJECT_BINARY_DIR}/install-test
                 "-DSANITIZER_FLAGS=${sanitizer_flags}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(InstalledPackage.BuildsAndRendersTheReadmeProgram PROPERTIES TIMEOUT 600)
