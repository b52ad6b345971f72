# The build's own machinery: the ccache launcher's handling of precompiled headers
# (cmake/ccache-launcher.sh), when ccache is installed. Builds three tiny files in a scratch folder
# with a scratch cache (about 2 s).
find_program(riemlab_test_ccache ccache)
if(riemlab_test_ccache)
  add_test(NAME "build: ccache launcher and precompiled headers"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_ccache_launcher.sh
                   ${PROJECT_SOURCE_DIR}/cmake/ccache-launcher.sh ${riemlab_test_ccache}
                   ${CMAKE_CXX_COMPILER})
  set_tests_properties("build: ccache launcher and precompiled headers" PROPERTIES LABELS build)
endif()

# The include graph: no cycle, and no folder including a layer above it.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME "build: no include cycle, layers include only what is below them"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.py
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties("build: no include cycle, layers include only what is below them"
                       PROPERTIES LABELS build)
endif()

# The engine installed as a CMake package, and docs/embedding.md's example built against it.
add_test(NAME "build: install the engine, build docs/embedding.md's example against it"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR} $<TARGET_FILE:riemlab> ${CMAKE_COMMAND}
                 ${CMAKE_CXX_COMPILER})
set_tests_properties("build: install the engine, build docs/embedding.md's example against it"
                     PROPERTIES LABELS build)
