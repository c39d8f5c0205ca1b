# One Boost.Test executable per file; tests/<module>/ links the module it tests (and what it needs).
set(_libs_core hire_core)
set(_libs_map hire_map)
set(_libs_spaces hire_spaces)
set(_libs_validity hire_validity)
set(_libs_sim hire_sim)
set(_libs_planners hire_planners hire_sim)
set(_libs_trajectory hire_trajectory)
set(_libs_exploration hire_exploration hire_sim)
set(_libs_e2e hire_exploration hire_sim hire_episode)
foreach(_m core map spaces validity sim planners trajectory exploration e2e)
  file(GLOB _files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${_m}/*.cpp")
  foreach(_f ${_files})
    hire_add_test(${_f} LIBS ${_libs_${_m}})
  endforeach()
endforeach()

# The benchmark report script (scripts/plot_benchmark.py), under Debian's python3 with matplotlib.
set(HIRE_PYTHON /usr/bin/python3 CACHE FILEPATH "python3 with matplotlib and numpy (report tests)")
add_test(NAME scripts/test_plot_benchmark
         COMMAND ${HIRE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_plot_benchmark.py)
set_tests_properties(scripts/test_plot_benchmark PROPERTIES LABELS scripts TIMEOUT 300)

# A sweep through GNU parallel (hire_benchmark --list / --episode / --merge) against a local one.
add_test(NAME scripts/test_benchmark_parallel
         COMMAND ${HIRE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/test_benchmark_parallel.py
                 $<TARGET_FILE:hire_benchmark>)
set_tests_properties(scripts/test_benchmark_parallel PROPERTIES LABELS scripts TIMEOUT 300)

# The browser replay (web/, docs/replay.md): a short corridor episode written with --replay,
# played in headless Chromium by the page's own test (needs web/node_modules: scripts/install-deps).
add_test(NAME web/replay_episode
         COMMAND $<TARGET_FILE:hire_explore> --world corridor --seed 1 --time-limit 60 --replay
                 --no-pictures --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/replay-episode)
set_tests_properties(web/replay_episode PROPERTIES FIXTURES_SETUP replay_episode LABELS web
                     TIMEOUT 300)
find_program(HIRE_NODE node REQUIRED)
add_test(NAME web/test_replay
         COMMAND ${HIRE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/web/test_replay.mjs
                 ${CMAKE_CURRENT_BINARY_DIR}/replay-episode ${CMAKE_CURRENT_BINARY_DIR}/replay-mid.png)
set_tests_properties(web/test_replay PROPERTIES FIXTURES_REQUIRED replay_episode LABELS web
                     TIMEOUT 300)

# Without timings of its own (a clean clone, as in CI) CTest starts tests in descending COST:
# the long ones first, so that both cores stay busy to the end. Under scripts/sanitize the
# people and overfly tests take 2-3 minutes each; started last, as in declaration order, they
# left one core idle for about 3 of the suite's 9.6 minutes (CPU 774 s over 575 s of wall
# time). The costs are the suite's seconds under ASan (e2e/test_episode: Release, 4x); a test
# left out ends the suite alone (sim/test_world_mesh, 81 s, before it had a cost).
foreach(_cost
    "exploration/test_explorer_people 165" "exploration/test_explorer_overfly 136"
    "e2e/test_episode 120" "planners/test_information_gain 91" "sim/test_world_mesh 81"
    "e2e/test_soak 71" "sim/test_world_cli 71" "exploration/test_explorer_completion 58"
    "sim/test_sensors_world 57" "planners/test_hire 29" "e2e/test_bad_input 28"
    "planners/test_path_shortcut 22" "scripts/test_benchmark_parallel 21"
    "planners/test_frontier_identity 20" "exploration/test_enclosed_unknown 15"
    "sim/test_sensors_camera 15")
  # A name that no longer names a test stops the configuration here.
  string(REPLACE " " ";" _pair "${_cost}")
  list(GET _pair 0 _name)
  list(GET _pair 1 _seconds)
  set_tests_properties(${_name} PROPERTIES COST ${_seconds})
endforeach()
