# libFuzzer targets (issue 7, hardening): the world loaders, the .bt loader, depth-image
# insertion, the mesh loader and the run configuration file. Built with clang and
# HIRE_SANITIZE=ON (AddressSanitizer + UBSan, applied to every target by
# cmake/HireTargets.cmake); scripts/asan-build configures that build (shared with scripts/sanitize), scripts/fuzz runs them.
# The top-level CMakeLists.txt adds this folder when HIRE_BUILD_FUZZ is set (-DHIRE_BUILD_FUZZ=ON).
option(HIRE_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HIRE_BUILD_FUZZ needs clang (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++, or run scripts/fuzz")
endif()
if(NOT HIRE_SANITIZE)
  message(WARNING "HIRE_BUILD_FUZZ without HIRE_SANITIZE: memory errors are not detected")
endif()

# Coverage feedback from the code under test, not only from the fuzz drivers: the modules the
# targets reach are instrumented too (libFuzzer's runtime comes with the drivers' link).
foreach(_m map sim episode)
  target_compile_options(hire_${_m} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

# hire_add_fuzz(<name> LIBS ...): fuzz_<name> from <name>.cpp, seeds in corpus/<name>/.
function(hire_add_fuzz name)
  cmake_parse_arguments(A "" "" "LIBS" ${ARGN})
  add_executable(fuzz_${name} ${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE ${HIRE_WARNINGS} -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE ${A_LIBS})
endfunction()

hire_add_fuzz(sdf_world LIBS hire_sim)
hire_add_fuzz(yaml_world LIBS hire_sim)
hire_add_fuzz(octomap_bt LIBS hire_map hire_sim)
hire_add_fuzz(depth_insert LIBS hire_map)
hire_add_fuzz(mesh_file LIBS hire_sim)
hire_add_fuzz(config_file LIBS hire_episode)

# fuzz_make_seeds writes the binary seeds (a tiny .bt made by OccupancyMap::save) into
# corpus/octomap_bt/; scripts/fuzz runs it before fuzzing.
add_executable(fuzz_make_seeds make_seeds.cpp)
target_compile_options(fuzz_make_seeds PRIVATE ${HIRE_WARNINGS})
target_link_libraries(fuzz_make_seeds PRIVATE hire_map)
