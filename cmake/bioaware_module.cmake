# bioaware_add_module(NAME DEPS ...): library bioaware_NAME from src/NAME/*.cpp and its
# GoogleTest executable bioaware_NAME_tests from tests/NAME/*.cpp, registered with CTest.
set(BIOAWARE_MODULE_LIBRARIES "" CACHE INTERNAL "")
function(bioaware_add_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;TEST_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(bioaware_${name} ${sources})
  target_include_directories(bioaware_${name} PUBLIC ${CMAKE_SOURCE_DIR}/include)
  target_link_libraries(bioaware_${name} PUBLIC ${ARG_DEPS})
  target_compile_definitions(bioaware_${name} PRIVATE BIOAWARE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set(BIOAWARE_MODULE_LIBRARIES ${BIOAWARE_MODULE_LIBRARIES} bioaware_${name} CACHE INTERNAL "")
  bioaware_add_test_suite(${name} DEPS bioaware_${name} ${ARG_TEST_DEPS})
endfunction()

# bioaware_add_test_suite(NAME DEPS ...): the GoogleTest executable bioaware_NAME_tests from
# tests/NAME/*.cpp (if any), linked to DEPS, registered with CTest under the label NAME. A
# suite without a library of its own (faults: test support) is declared with it alone.
function(bioaware_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/${name}/*.cpp)
  if(tests)
    add_executable(bioaware_${name}_tests ${tests} ${CMAKE_SOURCE_DIR}/tests/alloc_count.cpp)
    target_link_libraries(bioaware_${name}_tests PRIVATE ${ARG_DEPS} GTest::gtest_main GTest::gmock)
    target_include_directories(bioaware_${name}_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
    target_compile_definitions(bioaware_${name}_tests PRIVATE
      BIOAWARE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    gtest_discover_tests(bioaware_${name}_tests DISCOVERY_TIMEOUT 60
      PROPERTIES LABELS ${name})
  endif()
endfunction()
