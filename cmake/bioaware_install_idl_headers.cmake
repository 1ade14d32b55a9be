# Installs the C headers idlc generated (build/idl/<package>/msg/<Type>.h) into
# include/bioaware/ros2, without the build and source paths idlc writes into their banners and
# include guards (an installed file names neither tree). Run by `cmake --install` with
# BIOAWARE_IDL_BUILD_DIR and BIOAWARE_IDL_DEST set (CMakeLists.txt, network).
file(GLOB_RECURSE headers RELATIVE ${BIOAWARE_IDL_BUILD_DIR} ${BIOAWARE_IDL_BUILD_DIR}/*/msg/*.h)
set(dest ${BIOAWARE_IDL_DEST})
if(NOT IS_ABSOLUTE ${dest})
  set(dest ${CMAKE_INSTALL_PREFIX}/${dest})
endif()
foreach(h IN LISTS headers)
  file(READ ${BIOAWARE_IDL_BUILD_DIR}/${h} text)
  string(REGEX REPLACE "\n  File name: [^\n]*" "\n  File name: ${h}" text "${text}")
  string(REGEX REPLACE "\\.h$" ".idl" idl ${h})
  string(REGEX REPLACE "\n  Source: [^\n]*" "\n  Source: idl/ros2/${idl} (bioaware)" text "${text}")
  string(MAKE_C_IDENTIFIER "${h}" guard)
  string(TOUPPER "BIOAWARE_ROS2_${guard}" guard)
  string(REGEX REPLACE "DDSC_[A-Z0-9_]*_H" "${guard}" text "${text}")
  message(STATUS "Installing: $ENV{DESTDIR}${dest}/${h}")
  file(WRITE $ENV{DESTDIR}${dest}/${h} "${text}")
endforeach()
