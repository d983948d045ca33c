# The installable package (README "Using the library"): `cmake --install build --prefix P`
# puts the libraries, their headers (under P/include/fba/), the `fba` CLI, a CMake package
# (fbaConfig.cmake, fbaConfigVersion.cmake, namespaced targets fba::<name>) and pkg-config
# files (fba-<name>.pc per library, fba.pc for all of them) under P.
#
# A library joins the package with one line in its own CMakeLists.txt, after its
# target_link_libraries:
#
#     fba_install_library(<target> <name> [DEPENDS <third-party>...])
#
# It installs the library and the headers of its folder, exports it as fba::<name> (and adds
# that alias in the build), and lists it in fbaConfig.cmake and pkg-config. Its links to other
# fba libraries become fba::<name> links and fba-<name> Requires, so the layering rule of the
# README's target table stays visible to users. <third-party> names an entry of the table
# below; a new third-party dependency is one new entry there.

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FBA_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/fba)
set(FBA_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/fba)
set(FBA_INSTALL_PKGCONFIGDIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# Third-party dependencies: how fbaConfig.cmake finds each one (a CMake snippet that sets
# fba_FOUND to FALSE and returns when it is missing) and its pkg-config modules.
set(FBA_FFMPEG_MODULES libavcodec libavformat libavutil libswscale)
list(JOIN FBA_FFMPEG_MODULES " " _fba_ffmpeg_list)
set(FBA_DEPENDENCY_ZLIB_CMAKE [[find_dependency(ZLIB)]])
set(FBA_DEPENDENCY_ZLIB_PC "zlib")
set(FBA_DEPENDENCY_FFMPEG_CMAKE "find_dependency(PkgConfig)
  if(NOT TARGET PkgConfig::FBA_FFMPEG)
    pkg_check_modules(FBA_FFMPEG QUIET IMPORTED_TARGET ${_fba_ffmpeg_list})
  endif()
  if(NOT TARGET PkgConfig::FBA_FFMPEG)
    set(fba_FOUND FALSE)
    set(fba_NOT_FOUND_MESSAGE \"fba: FFmpeg's ${_fba_ffmpeg_list} (pkg-config) not found\")
    return()
  endif()")
set(FBA_DEPENDENCY_FFMPEG_PC "${_fba_ffmpeg_list}")
set(FBA_DEPENDENCY_Eigen3_CMAKE [[find_dependency(Eigen3 NO_MODULE)]])
set(FBA_DEPENDENCY_Eigen3_PC "eigen3")

set_property(GLOBAL PROPERTY FBA_PACKAGE_LIBRARIES "")

function(fba_install_library target name)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "DEPENDS")
  foreach(dep IN LISTS arg_DEPENDS)
    if(NOT DEFINED FBA_DEPENDENCY_${dep}_CMAKE)
      message(FATAL_ERROR "fba_install_library(${target}): no entry '${dep}' in tools/package/fba_package.cmake")
    endif()
  endforeach()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  add_library(fba::${name} ALIAS ${target})
  install(TARGETS ${target} EXPORT fbaTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  install(FILES ${headers} DESTINATION ${FBA_INSTALL_INCLUDEDIR}/${folder})
  set_property(GLOBAL APPEND PROPERTY FBA_PACKAGE_LIBRARIES ${target})
  set_property(GLOBAL PROPERTY FBA_PACKAGE_${target}_DEPENDS ${arg_DEPENDS})
endfunction()

# Writes the package files; called once, after every library has been added.
function(fba_write_package)
  get_property(libraries GLOBAL PROPERTY FBA_PACKAGE_LIBRARIES)
  set(components "")
  set(component_links "")
  set(dependency_blocks "")
  set(pc_all "")
  file(RELATIVE_PATH pc_to_prefix /prefix/${FBA_INSTALL_PKGCONFIGDIR} /prefix)
  foreach(target IN LISTS libraries)
    get_target_property(name ${target} EXPORT_NAME)
    list(APPEND components ${name})
    list(PREPEND pc_all fba-${name})  # most dependent first: static link order
    # Links to our own libraries, PUBLIC or PRIVATE (a static library passes both on).
    get_target_property(links ${target} LINK_LIBRARIES)
    set(fba_links "")
    set(pc_requires "")
    foreach(link IN LISTS links)
      if(link IN_LIST libraries)
        get_target_property(link_name ${link} EXPORT_NAME)
        list(APPEND fba_links ${link_name})
        list(APPEND pc_requires fba-${link_name})
      endif()
    endforeach()
    string(APPEND component_links "set(_fba_links_${name} ${fba_links})\n")
    get_property(deps GLOBAL PROPERTY FBA_PACKAGE_${target}_DEPENDS)
    if(deps)
      string(APPEND dependency_blocks "if(${name} IN_LIST _fba_needed)\n")
      foreach(dep IN LISTS deps)
        string(APPEND dependency_blocks "  ${FBA_DEPENDENCY_${dep}_CMAKE}\n")
        list(APPEND pc_requires ${FBA_DEPENDENCY_${dep}_PC})
      endforeach()
      string(APPEND dependency_blocks "endif()\n")
    endif()
    list(JOIN pc_requires " " pc_requires)
    if(pc_requires)
      set(pc_requires "Requires: ${pc_requires}\n")
    endif()
    get_target_property(output ${target} OUTPUT_NAME)
    if(NOT output)
      set(output ${target})
    endif()
    file(WRITE ${PROJECT_BINARY_DIR}/package/fba-${name}.pc
"prefix=\${pcfiledir}/${pc_to_prefix}
libdir=\${prefix}/${CMAKE_INSTALL_LIBDIR}
includedir=\${prefix}/${FBA_INSTALL_INCLUDEDIR}

Name: fba-${name}
Description: fba::${name}, a library of the MPEG-4 Face and Body Animation toolkit
Version: ${PROJECT_VERSION}
${pc_requires}Libs: -L\${libdir} -l${output}
Cflags: -I\${includedir}
")
  endforeach()
  list(JOIN pc_all " " pc_all)
  file(WRITE ${PROJECT_BINARY_DIR}/package/fba.pc
"Name: fba
Description: MPEG-4 Face and Body Animation toolkit: every library (codec, synthesis, render, video, ...)
Version: ${PROJECT_VERSION}
Requires: ${pc_all}
")
  set(FBA_PACKAGE_COMPONENTS ${components})
  set(FBA_PACKAGE_COMPONENT_LINKS ${component_links})
  set(FBA_PACKAGE_DEPENDENCIES ${dependency_blocks})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/tools/package/fbaConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/package/fbaConfig.cmake INSTALL_DESTINATION ${FBA_INSTALL_CMAKEDIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/fbaConfigVersion.cmake
                                   VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(EXPORT fbaTargets NAMESPACE fba:: DESTINATION ${FBA_INSTALL_CMAKEDIR})
  install(FILES ${PROJECT_BINARY_DIR}/package/fbaConfig.cmake ${PROJECT_BINARY_DIR}/package/fbaConfigVersion.cmake
          DESTINATION ${FBA_INSTALL_CMAKEDIR})
  file(GLOB pc_files ${PROJECT_BINARY_DIR}/package/*.pc)
  install(FILES ${pc_files} DESTINATION ${FBA_INSTALL_PKGCONFIGDIR})
endfunction()
