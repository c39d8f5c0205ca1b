# cmake --install <build> --prefix P: headers, the module libraries, the command-line tools,
# config/ and scripts/plot_benchmark.py, and the CMake package (lib/cmake/hire) with which another
# project does find_package(hire REQUIRED) and links hire::hire (or one module, hire::<module>).

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(HIRE_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/hire")
set(HIRE_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/hire")

# Installed tools and libraries find the HIRE libraries next to themselves (no LD_LIBRARY_PATH).
file(RELATIVE_PATH _hire_bin_to_lib "/p/${CMAKE_INSTALL_BINDIR}" "/p/${CMAKE_INSTALL_LIBDIR}")

set(_hire_export hire)
foreach(_m ${HIRE_MODULES})
  set_target_properties(hire_${_m} PROPERTIES EXPORT_NAME ${_m})  # hire::<module>
  get_target_property(_type hire_${_m} TYPE)
  if(_type STREQUAL "SHARED_LIBRARY")
    set_target_properties(hire_${_m} PROPERTIES INSTALL_RPATH "$ORIGIN")
  endif()
  list(APPEND _hire_export hire_${_m})
endforeach()
install(TARGETS ${_hire_export} EXPORT hire-targets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/hire DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

foreach(_tool hire_explore hire_benchmark hire_world hire_roadmap_benchmark)
  if(TARGET ${_tool})
    set_target_properties(${_tool} PROPERTIES INSTALL_RPATH "$ORIGIN/${_hire_bin_to_lib}")
    install(TARGETS ${_tool} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()

# config/ may be empty or absent; whatever is there is installed.
install(DIRECTORY config/ DESTINATION ${HIRE_INSTALL_DATADIR}/config OPTIONAL)
# hire_benchmark looks for <bin>/../share/hire/scripts/plot_benchmark.py (findPlotScript).
install(PROGRAMS scripts/plot_benchmark.py DESTINATION ${HIRE_INSTALL_DATADIR}/scripts)

# The package: hire-targets.cmake (exported targets, namespace hire::), hire-config.cmake (finds
# the dependencies again and recreates the hire::deps_* interface targets), the version file.
install(EXPORT hire-targets NAMESPACE hire:: FILE hire-targets.cmake
        DESTINATION ${HIRE_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/hire-config.cmake.in
  "${PROJECT_BINARY_DIR}/hire-config.cmake" INSTALL_DESTINATION ${HIRE_INSTALL_CMAKEDIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/hire-config-version.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/hire-config.cmake" "${PROJECT_BINARY_DIR}/hire-config-version.cmake"
        cmake/HireLibraryDependencies.cmake DESTINATION ${HIRE_INSTALL_CMAKEDIR})
