# Helpers that give every module, test and benchmark the same shape.

set(HIRE_WARNINGS -Wall -Wextra -Wpedantic)
if(HIRE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

set(HIRE_MODULES "" CACHE INTERNAL "")

# hire_add_module(<name> DEPS ...): library hire_<name> from src/<name>/**.cpp, headers in
# include/hire/<name>/. A module without sources yet is an INTERFACE library.
# A third-party DEPS entry hire_deps_<x> becomes hire::deps_<x> in the installed package, where
# hire-config.cmake recreates it (HireLibraryDependencies.cmake).
function(hire_add_module name)
  cmake_parse_arguments(A "" "" "DEPS" ${ARGN})
  set(_deps "")
  foreach(_d ${A_DEPS})
    if(_d MATCHES "^hire_deps_(.+)$")
      list(APPEND _deps "$<BUILD_INTERFACE:${_d}>" "$<INSTALL_INTERFACE:hire::deps_${CMAKE_MATCH_1}>")
    else()
      list(APPEND _deps ${_d})
    endif()
  endforeach()
  file(GLOB_RECURSE _src CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/src/${name}/*.cpp")
  if(_src)
    add_library(hire_${name} SHARED ${_src})
    target_include_directories(hire_${name} PUBLIC
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
    target_compile_options(hire_${name} PRIVATE ${HIRE_WARNINGS})
    target_link_libraries(hire_${name} PUBLIC ${_deps})
    target_compile_features(hire_${name} PUBLIC cxx_std_17)
  else()
    add_library(hire_${name} INTERFACE)
    target_include_directories(hire_${name} INTERFACE
      $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
    target_link_libraries(hire_${name} INTERFACE ${_deps})
    target_compile_features(hire_${name} INTERFACE cxx_std_17)
  endif()
  add_library(hire::${name} ALIAS hire_${name})
  set(HIRE_MODULES ${HIRE_MODULES} ${name} CACHE INTERNAL "")
endfunction()

# hire_add_test(<file.cpp> LIBS ...): one Boost.Test executable per file, registered with CTest.
function(hire_add_test file)
  cmake_parse_arguments(A "" "" "LIBS;LABELS" ${ARGN})
  get_filename_component(_n ${file} NAME_WE)
  get_filename_component(_d ${file} DIRECTORY)
  get_filename_component(_mod ${_d} NAME)
  set(_t test_${_mod}_${_n})
  add_executable(${_t} ${file})
  target_compile_options(${_t} PRIVATE ${HIRE_WARNINGS})
  target_compile_definitions(${_t} PRIVATE BOOST_TEST_DYN_LINK
    HIRE_SHARED_WORLDS="${HIRE_SHARED_WORLDS}" HIRE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HIRE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_link_libraries(${_t} PRIVATE ${A_LIBS} Boost::unit_test_framework)
  target_include_directories(${_t} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  add_test(NAME ${_mod}/${_n} COMMAND ${_t} --log_level=test_suite --report_level=short)
  set_tests_properties(${_mod}/${_n} PROPERTIES LABELS "${_mod};${A_LABELS}" TIMEOUT 900)
endfunction()

# hire_add_benchmark(<file.cpp> LIBS ...): one Google Benchmark executable per file.
function(hire_add_benchmark file)
  cmake_parse_arguments(A "" "" "LIBS" ${ARGN})
  get_filename_component(_n ${file} NAME_WE)
  add_executable(bench_${_n} ${file})
  target_compile_options(bench_${_n} PRIVATE ${HIRE_WARNINGS})
  target_compile_definitions(bench_${_n} PRIVATE HIRE_SHARED_WORLDS="${HIRE_SHARED_WORLDS}")
  target_link_libraries(bench_${_n} PRIVATE ${A_LIBS} benchmark::benchmark)
endfunction()
