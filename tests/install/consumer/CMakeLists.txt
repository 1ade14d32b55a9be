# An outside project using an installed bioaware through find_package (tests/install/).
# Configure with -DCMAKE_PREFIX_PATH=<install prefix>.
cmake_minimum_required(VERSION 3.21)
project(bioaware_consumer LANGUAGES CXX)

find_package(bioaware 0.1 REQUIRED COMPONENTS kinematics grasp)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE bioaware::kinematics bioaware::grasp)
target_compile_definitions(consumer PRIVATE CONSUMER_GRASP=1)
