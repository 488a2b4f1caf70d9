# One GoogleTest binary per source folder (tests mirror the tree), registered with CTest test by test.
find_package(GTest REQUIRED)
include(GoogleTest)

# ab_add_test(NAME SOURCES... LIBS ...) builds tests/NAME and registers every TEST with CTest.
function(ab_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main ab_common)
  target_compile_definitions(${name} PRIVATE
    AB_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    AB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
endfunction()

add_subdirectory(base)
add_subdirectory(geometry)
add_subdirectory(io)
add_subdirectory(app)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt AND TARGET ab_render)
  add_subdirectory(render)
endif()

# Layering: geometry must not include io/render/app/shaders headers; render must not include io/app; the rooms
# of geometry/ point down and keep their private headers (tests/check_layering.cmake).
add_test(NAME layering.dependencies_point_down
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)

# The attribute catalogue's promise: the draft angle, a parameterised attribute, is named in at most 4 product
# files (its catalogue row, its code, its formula, the Attribute enum).
add_test(NAME catalogue.draft_in_at_most_4_files
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DWORD=draft -DMAX=4 -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_catalogue_spread.cmake)

# Every tracked C++ file is formatted by the root .clang-format (clang-format 14): scripts/check-format
# lists the files that are not; `scripts/check-format --fix` formats them.
add_test(NAME format.clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format)

# STYLE's size rules on the product: no function over 80 lines, no file over 600 (scripts/check-size).
add_test(NAME size.functions_and_files COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-size)

# The Python module (python/): pytest with the interpreter it was built for, one CTest test per file of
# python/tests. pytest's "no tests collected" (exit 5) and any skip fail the test: none may pass unseen.
if(TARGET ab_python)
  file(GLOB ab_python_tests RELATIVE ${PROJECT_SOURCE_DIR}/python/tests ${PROJECT_SOURCE_DIR}/python/tests/test_*.py)
  foreach(file ${ab_python_tests})
    string(REGEX REPLACE "^test_(.*)\\.py$" "\\1" name ${file})
    add_test(NAME python.${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests/${file}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;AB_CLI=$<TARGET_FILE:attrblocks>;PYTHONDONTWRITEBYTECODE=1"
      FAIL_REGULAR_EXPRESSION "[0-9]+ skipped|no tests ran")
  endforeach()
endif()
