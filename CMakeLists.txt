# bioaware: C++ toolkit for bio-inspired robotic hands and haptics.
cmake_minimum_required(VERSION 3.20)
project(bioaware VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)   # the module libraries also go into the Python extension
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# The build tree mirrors the installed data folder share/bioaware (models, plot script, web
# front end), so the run-time search of core/model_path.hpp finds it from build/bin, build/lib
# and build/python alike, and nothing compiled in names the source tree.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/bioaware)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/models ${CMAKE_BINARY_DIR}/share/bioaware/models SYMBOLIC)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/scripts ${CMAKE_BINARY_DIR}/share/bioaware/scripts SYMBOLIC)
file(CREATE_LINK ${CMAKE_BINARY_DIR}/web ${CMAKE_BINARY_DIR}/share/bioaware/web SYMBOLIC)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # base_dir makes cached objects hit across clones (CI builds a fresh clone each run);
  # nohashdir keeps that true where debug info is on (the sanitizer tree's line tables would
  # otherwise put the clone's directory into every hash).
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}
      CCACHE_NOHASHDIR=1 ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(NLopt REQUIRED)   # grasp: the optimal compliant grasp (SLSQP)
find_package(Qhull REQUIRED)   # grasp: Ferrari-Canny epsilon (convex hull)
find_package(Boost 1.74 REQUIRED)   # server: Beast/Asio (header-only)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)   # server: MATLAB .mat recordings
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)   # ftsense: ATI .cal calibration files

add_compile_options(-Wall -Wextra -Wpedantic)
include(cmake/bioaware_sanitize.cmake)   # BIOAWARE_SANITIZE, BIOAWARE_FUZZ, BIOAWARE_BENCH

include(CTest)
include(GoogleTest)
include(cmake/bioaware_module.cmake)

# The modules (DESIGN.md): a library each, its GoogleTest suite beside it.
bioaware_add_module(core DEPS Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
bioaware_add_module(kinematics DEPS bioaware_core)
bioaware_add_module(grasp DEPS bioaware_kinematics NLopt::nlopt Qhull::qhull_r)
bioaware_add_module(psychophysics DEPS bioaware_core NLopt::nlopt Boost::boost)
bioaware_add_module(ftsense DEPS bioaware_core PkgConfig::TINYXML2)
bioaware_add_module(devices DEPS bioaware_core)
bioaware_add_module(impedance DEPS bioaware_core)
bioaware_add_module(softness DEPS bioaware_core opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
bioaware_add_module(faults DEPS bioaware_impedance bioaware_softness bioaware_devices)
bioaware_add_module(server DEPS bioaware_devices bioaware_psychophysics bioaware_softness bioaware_impedance bioaware_ftsense Boost::boost Threads::Threads PkgConfig::MATIO)

# network (DESIGN.md layer 5, beside server): the ROS 2-compatible DDS bridge on Cyclone DDS, its
# message types generated from idl/ by idlc at build time (docs/network.md). Optional.
option(BIOAWARE_NETWORK "Build the network module (Cyclone DDS): bioaware bridge, serve's ft_sensor: dds" ON)
if(BIOAWARE_NETWORK)
  # idlc generates C: compile it with the C++ compiler's C sibling (clang++-14 -> clang-14 in
  # the sanitizer tree, whose -fsanitize=fuzzer-no-link gcc would not take).
  if(NOT CMAKE_C_COMPILER AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    string(REGEX REPLACE "clang\\+\\+" "clang" BIOAWARE_C_COMPILER "${CMAKE_CXX_COMPILER}")
    set(CMAKE_C_COMPILER ${BIOAWARE_C_COMPILER})
  endif()
  enable_language(C)
  if(CCACHE_PROGRAM)
    set(CMAKE_C_COMPILER_LAUNCHER ${CMAKE_CXX_COMPILER_LAUNCHER})
  endif()
  find_package(CycloneDDS 0.10 REQUIRED)
  add_subdirectory(idl)
  bioaware_add_module(network DEPS bioaware_server CycloneDDS::ddsc)
  # The generated sources are compiled into this library only; their headers are public.
  target_link_libraries(bioaware_network PRIVATE bioaware_ros2_types)
  target_include_directories(bioaware_network PUBLIC ${CMAKE_BINARY_DIR}/idl)
  # DDS tests (GoogleTest and the bridge's) run on the loopback-only Cyclone configuration.
  set(BIOAWARE_DDS_TEST_CONFIG ${CMAKE_SOURCE_DIR}/tests/network/cyclonedds-loopback.xml)
endif()

# Reproduction of the thesis's experiments: one section per module.
file(GLOB BIOAWARE_REPRODUCE_SOURCES CONFIGURE_DEPENDS src/reproduce/*.cpp)
add_library(bioaware_reproduce ${BIOAWARE_REPRODUCE_SOURCES})
target_link_libraries(bioaware_reproduce PUBLIC ${BIOAWARE_MODULE_LIBRARIES})
target_compile_definitions(bioaware_reproduce PRIVATE
  BIOAWARE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The command line.
file(GLOB BIOAWARE_CLI_SOURCES CONFIGURE_DEPENDS apps/bioaware/*.cpp)
add_executable(bioaware ${BIOAWARE_CLI_SOURCES})
target_link_libraries(bioaware PRIVATE bioaware_reproduce CLI11::CLI11)
target_compile_definitions(bioaware PRIVATE
  BIOAWARE_VERSION="${PROJECT_VERSION}" BIOAWARE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(BIOAWARE_NETWORK)
  target_compile_definitions(bioaware PRIVATE BIOAWARE_HAVE_NETWORK=1)
endif()

# Benchmarks against peers measured in the same run.
if(BIOAWARE_BENCH)
file(GLOB BIOAWARE_BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
add_executable(bioaware-bench ${BIOAWARE_BENCH_SOURCES})
target_link_libraries(bioaware-bench PRIVATE ${BIOAWARE_MODULE_LIBRARIES}
  benchmark::benchmark orocos-kdl)
target_include_directories(bioaware-bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_compile_definitions(bioaware-bench PRIVATE BIOAWARE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(BIOAWARE_NETWORK)   # network/wrench_publish runs bioaware-dds-probe as its subscriber
  target_compile_definitions(bioaware-bench PRIVATE BIOAWARE_HAVE_NETWORK=1)
endif()
endif()

# CLI contract tests: run the real binary, check its JSON and exit codes.
add_test(NAME cli_contract
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/cli/run_cli_tests.py
          $<TARGET_FILE:bioaware> ${CMAKE_SOURCE_DIR})
set_tests_properties(cli_contract PROPERTIES TIMEOUT 600)

# Python bindings (pybind11): build/python/bioaware, tests through pytest (docs/python.md).
# Not in the sanitizer tree: an ASan extension cannot load into Debian's uninstrumented python3.
if(NOT BIOAWARE_SANITIZE)
  add_subdirectory(python)
endif()
# The dashboard's front end (web/: Vite) into build/web, rebuilt when its sources change.
file(GLOB_RECURSE BIOAWARE_WEB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/web/src/*
     ${CMAKE_SOURCE_DIR}/web/index.html ${CMAKE_SOURCE_DIR}/web/package.json
     ${CMAKE_SOURCE_DIR}/web/package-lock.json ${CMAKE_SOURCE_DIR}/web/vite.config.js)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/web/index.html
  COMMAND ${CMAKE_SOURCE_DIR}/scripts/build-web ${CMAKE_BINARY_DIR}/web
  DEPENDS ${BIOAWARE_WEB_SOURCES} ${CMAKE_SOURCE_DIR}/scripts/build-web
  COMMENT "Building the dashboard front end (scripts/build-web)")
add_custom_target(web ALL DEPENDS ${CMAKE_BINARY_DIR}/web/index.html)

# Test peers for serve's real-device configurations: the FYD-2 board on a pty, a fake Net F/T.
add_executable(bioaware-fake-devices tests/peers/fake_devices.cpp)
target_link_libraries(bioaware-fake-devices PRIVATE bioaware_devices Threads::Threads)

# The DDS tests (docs/network.md): a second process subscribing to the bridge, built from the
# project's IDL; the bridge's contract with it on the loopback-only Cyclone configuration.
if(BIOAWARE_NETWORK)
  add_executable(bioaware-dds-probe tests/peers/dds_probe.cpp)
  target_link_libraries(bioaware-dds-probe PRIVATE bioaware_network)
  if(TARGET bioaware-bench)
    add_dependencies(bioaware-bench bioaware-dds-probe)
  endif()
  add_test(NAME network_bridge
    COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/network/test_bridge.py $<TARGET_FILE:bioaware>
            $<TARGET_FILE:bioaware-dds-probe> ${BIOAWARE_DDS_TEST_CONFIG} $<TARGET_FILE:bioaware-fake-devices>)
  set_tests_properties(network_bridge PROPERTIES TIMEOUT 600 LABELS network)
endif()

# Dashboard: the server's contract over raw sockets, and the end-to-end test in chromium.
add_test(NAME dashboard_server
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/dashboard/test_server.py $<TARGET_FILE:bioaware>
          $<TARGET_FILE:bioaware-fake-devices>)
set_tests_properties(dashboard_server PROPERTIES TIMEOUT 300 LABELS dashboard)
# The browser run once, in the main tree; the sanitizer tree runs the server tests above.
if(NOT BIOAWARE_SANITIZE)
  add_test(NAME dashboard_e2e
    COMMAND node ${CMAKE_SOURCE_DIR}/tests/dashboard/e2e.mjs $<TARGET_FILE:bioaware>
            ${CMAKE_BINARY_DIR}/web ${CMAKE_BINARY_DIR}/test-artifacts)
  set_tests_properties(dashboard_e2e PROPERTIES TIMEOUT 300 LABELS dashboard)
  add_test(NAME dashboard_e2e_fyd
    COMMAND node ${CMAKE_SOURCE_DIR}/tests/dashboard/e2e_fyd.mjs $<TARGET_FILE:bioaware>
            ${CMAKE_BINARY_DIR}/web ${CMAKE_BINARY_DIR}/test-artifacts)
  set_tests_properties(dashboard_e2e_fyd PROPERTIES TIMEOUT 300 LABELS dashboard)
endif()

# Fuzz targets over every input boundary and their corpus regression tests (BIOAWARE_FUZZ).
if(BIOAWARE_FUZZ)
  add_subdirectory(fuzz)
endif()
if(BIOAWARE_SANITIZE)   # after every module's gtest_discover_tests include (docs/reliability.md)
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
    ${CMAKE_SOURCE_DIR}/cmake/sanitizer_test_exceptions.cmake)
endif()
