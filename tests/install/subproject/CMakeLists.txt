# An outside project building bioaware inside itself through add_subdirectory (tests/install/).
# Configure with -DBIOAWARE_SOURCE=<bioaware's source tree>.
cmake_minimum_required(VERSION 3.21)
project(bioaware_subproject LANGUAGES CXX)

include(CTest)   # the parent's BUILD_TESTING must not build bioaware's own tests
# EXCLUDE_FROM_ALL: only the modules this program links are built (core and kinematics: the
# grasp half of the program is left out to keep the test's compile short).
add_subdirectory(${BIOAWARE_SOURCE} bioaware EXCLUDE_FROM_ALL)
add_executable(consumer ${CMAKE_CURRENT_SOURCE_DIR}/../consumer/main.cpp)
target_link_libraries(consumer PRIVATE bioaware::kinematics)
