# Command-line tools (installed) and examples. demos/embed/ is a separate project built against the
# installed package only (scripts/check-install), not part of this build.
foreach(_tool hire_world hire_explore hire_benchmark hire_roadmap_benchmark)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_tool}.cpp")
    add_executable(${_tool} ${_tool}.cpp)
    target_compile_options(${_tool} PRIVATE ${HIRE_WARNINGS})
    target_link_libraries(${_tool} PRIVATE hire hire_sim hire_episode CLI11::CLI11)
  endif()
endforeach()
