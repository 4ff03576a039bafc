# texgraph against OpenGL fixed function (OSMesa): labels "validation" (the engine side renders with the
# validation layers on) and "gl" (this directory's label, which every test registered here carries).
set_property(DIRECTORY PROPERTY LABELS gl)
add_executable(texgraph_gl_oracle_tests test_gl_oracle.cpp oracle_compare.cpp ${PROJECT_SOURCE_DIR}/tests/render/main.cpp)
target_link_libraries(texgraph_gl_oracle_tests PRIVATE texgraph_gl_oracle texgraph_test_support)
target_precompile_headers(texgraph_gl_oracle_tests REUSE_FROM texgraph_test_support)
gtest_discover_tests(texgraph_gl_oracle_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 300
                     LABELS validation)
