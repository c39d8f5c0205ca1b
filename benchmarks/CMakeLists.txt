# Google Benchmark micro-benchmarks: benchmarks/<module>_*.cpp links hire_<module> (+ sim for worlds).
find_package(benchmark REQUIRED)  # provides benchmark::benchmark
file(GLOB _files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(_f ${_files})
  get_filename_component(_n ${_f} NAME_WE)
  string(REGEX REPLACE "_.*" "" _m ${_n})
  if(TARGET hire_${_m})
    hire_add_benchmark(${_f} LIBS hire_${_m} hire_sim)
  else()
    hire_add_benchmark(${_f} LIBS hire hire_sim)
  endif()
endforeach()
