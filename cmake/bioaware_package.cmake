# The installed package around the modules: share/bioaware (models, plot script, web front end;
# mirrored in the build tree), bioawareConfig.cmake with its version file, pkg-config files.
include_guard(GLOBAL)
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)

set(BIOAWARE_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/bioaware)
set(BIOAWARE_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/bioaware)

# The build tree mirrors share/bioaware, so that the run-time search of core/model_path.hpp
# finds it from build/bin, build/lib and build/python alike (and nothing compiled in names the
# source tree): models/ and scripts/ link to the sources, web/ to the front end's build.
function(bioaware_link_build_share)
  set(share ${PROJECT_BINARY_DIR}/share/bioaware)
  file(MAKE_DIRECTORY ${share})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/models ${share}/models SYMBOLIC)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/scripts ${share}/scripts SYMBOLIC)
  if(BIOAWARE_WEB)
    file(CREATE_LINK ${PROJECT_BINARY_DIR}/web ${share}/web SYMBOLIC)
  endif()
endfunction()

# After the last bioaware_add_module(): installs the data and writes the package's files.
function(bioaware_install_package)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${BIOAWARE_DATA_INSTALL_DIR}/models
    COMPONENT bioaware)
  install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot.py
    DESTINATION ${BIOAWARE_DATA_INSTALL_DIR}/scripts COMPONENT bioaware)

  # bioawareConfig.cmake: the modules and their module dependencies, in dependency order.
  set(dependencies "")
  foreach(m IN LISTS BIOAWARE_MODULES)
    get_property(deps GLOBAL PROPERTY bioaware_module_deps_${m})
    string(REPLACE ";" " " deps "${deps}")
    string(APPEND dependencies "set(_bioaware_deps_${m} ${deps})\n")
  endforeach()
  set(BIOAWARE_MODULE_DEPENDENCIES "${dependencies}")
  string(REPLACE ";" " " BIOAWARE_MODULE_NAMES "${BIOAWARE_MODULES}")
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/bioawareConfig.cmake.in
    ${PROJECT_BINARY_DIR}/bioaware-config/bioawareConfig.cmake
    INSTALL_DESTINATION ${BIOAWARE_CMAKE_INSTALL_DIR}
    PATH_VARS CMAKE_INSTALL_INCLUDEDIR BIOAWARE_DATA_INSTALL_DIR)
  # 0.x: a minor version may break the API, so only the same major.minor is compatible.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/bioaware-config/bioawareConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/bioaware-config/bioawareConfig.cmake
    ${PROJECT_BINARY_DIR}/bioaware-config/bioawareConfigVersion.cmake
    DESTINATION ${BIOAWARE_CMAKE_INSTALL_DIR} COMPONENT bioaware)

  # pkg-config: bioaware_NAME.pc per module and bioaware.pc for them all, prefix found from the
  # file's own place (relocatable). They describe shared libraries: a static build's private
  # dependencies are known to CMake's config only.
  if(BIOAWARE_SHARED)
    set(pcdir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
    file(RELATIVE_PATH to_prefix /${pcdir} /)
    string(REGEX REPLACE "/$" "" to_prefix "${to_prefix}")
    string(CONCAT head "prefix=\${pcfiledir}/${to_prefix}\nlibdir=\${prefix}/${CMAKE_INSTALL_LIBDIR}\n"
           "includedir=\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}\n\n")
    set(all "")
    foreach(m IN LISTS BIOAWARE_MODULES)
      get_property(deps GLOBAL PROPERTY bioaware_module_deps_${m})
      get_property(pc GLOBAL PROPERTY bioaware_module_pc_${m})
      list(TRANSFORM deps PREPEND bioaware_)
      string(REPLACE ";" " " requires "${deps};${pc}")
      string(STRIP "${requires}" requires)
      file(WRITE ${PROJECT_BINARY_DIR}/bioaware-config/bioaware_${m}.pc "${head}"
        "Name: bioaware_${m}\nDescription: bioaware module ${m}\nVersion: ${PROJECT_VERSION}\n"
        "Requires: ${requires}\nLibs: -L\${libdir} -lbioaware_${m}\nCflags: -I\${includedir}\n")
      list(APPEND all bioaware_${m})
      install(FILES ${PROJECT_BINARY_DIR}/bioaware-config/bioaware_${m}.pc DESTINATION ${pcdir}
        COMPONENT bioaware)
    endforeach()
    string(REPLACE ";" " " all "${all}")
    file(WRITE ${PROJECT_BINARY_DIR}/bioaware-config/bioaware.pc "${head}"
      "Name: bioaware\nDescription: bio-inspired robotic hands and haptics (A. Serio's thesis), "
      "every module (compile with -std=c++20)\nVersion: ${PROJECT_VERSION}\nRequires: ${all}\n"
      "Cflags: -I\${includedir}\n")
    install(FILES ${PROJECT_BINARY_DIR}/bioaware-config/bioaware.pc DESTINATION ${pcdir}
      COMPONENT bioaware)
  endif()
endfunction()
