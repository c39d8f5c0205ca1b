cmake_minimum_required(VERSION 3.16)
project(hire VERSION 0.1.0 LANGUAGES CXX)

# HIRE: Heuristic-based Incremental Probabilistic Roadmap Exploration as OMPL planners,
# with a headless simulator and benchmarks. Layers depend downward only:
#   map -> spaces -> validity -> planners -> trajectory -> exploration ; sim is a data source.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(HIRE_BUILD_TESTS "Build the unit and end-to-end tests" ON)
option(HIRE_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(HIRE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
# The authors' real worlds ship in worlds/ (sdf/, octomap/, models/, with their LICENSE files).
set(HIRE_SHARED_WORLDS "${CMAKE_CURRENT_SOURCE_DIR}/worlds" CACHE PATH
    "Folder of the real worlds (sdf/, octomap/); tests that need them are skipped when absent")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(HireDependencies)
include(HireTargets)

# core: general types and utilities (geometry, errors, parameter tables, timing, file access,
# tours, people as boxes); every other module depends on it, it on none.
hire_add_module(core DEPS Eigen3::Eigen)
hire_add_module(map DEPS hire_core hire_deps_octomap)
hire_add_module(spaces DEPS hire_map hire_deps_ompl)
hire_add_module(validity DEPS hire_spaces hire_deps_fcl)
hire_add_module(planners DEPS hire_validity hire_deps_opencv Boost::graph)
hire_add_module(trajectory DEPS hire_map hire_deps_lbfgs)
hire_add_module(exploration DEPS hire_planners hire_trajectory)
hire_add_module(sim DEPS hire_map hire_deps_sdformat hire_deps_assimp hire_deps_yaml
                nlohmann_json::nlohmann_json)
# The glue that runs one simulated exploration episode (hire_explore, hire_benchmark).
hire_add_module(episode DEPS hire_exploration hire_sim)
# The build's identity (version, git describe, compiler and flags) for each episode's build.json,
# regenerated at every build (episode::buildInfo).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _hire_bt)
add_custom_target(hire_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/HireBuildInfoData.h
          -DVERSION=${PROJECT_VERSION}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          "-DFLAGS=${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_hire_bt}}"
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/HireBuildInfo.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/HireBuildInfoData.h
  COMMENT "HIRE build identity")
add_dependencies(hire_episode hire_build_info)
target_include_directories(hire_episode PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# Umbrella target: everything a user embeds.
add_library(hire INTERFACE)
add_library(hire::hire ALIAS hire)
foreach(_m ${HIRE_MODULES})
  target_link_libraries(hire INTERFACE hire_${_m})
endforeach()

add_subdirectory(demos)
if(HIRE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HIRE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(HIRE_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
include(HireInstall)
