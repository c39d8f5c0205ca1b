# Third-party dependencies, all Debian bookworm packages (scripts/install-deps lists them).
# Every third-party include directory is SYSTEM so that -Wall -Wextra applies to our code only.

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED COMPONENTS graph unit_test_framework serialization filesystem system)
find_package(octomap REQUIRED)
find_package(dynamicEDT3D REQUIRED)
find_package(fcl REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc features2d imgcodecs videoio)
find_package(sdformat12 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
# OMPL 1.5.2's config (lower case) gives variables only, no target.
find_package(ompl REQUIRED)

function(hire_interface_dep name)
  cmake_parse_arguments(A "" "" "INCLUDES;LIBS" ${ARGN})
  add_library(${name} INTERFACE)
  if(A_INCLUDES)
    target_include_directories(${name} SYSTEM INTERFACE ${A_INCLUDES})
  endif()
  if(A_LIBS)
    target_link_libraries(${name} INTERFACE ${A_LIBS})
  endif()
endfunction()

hire_interface_dep(hire_deps_ompl INCLUDES ${OMPL_INCLUDE_DIRS}
                   LIBS ${OMPL_LIBRARIES} Boost::serialization Boost::filesystem Boost::system)
hire_interface_dep(hire_deps_octomap INCLUDES ${OCTOMAP_INCLUDE_DIRS} ${DYNAMICEDT3D_INCLUDE_DIRS}
                   LIBS ${OCTOMAP_LIBRARIES} ${DYNAMICEDT3D_LIBRARIES})
hire_interface_dep(hire_deps_fcl LIBS fcl)
hire_interface_dep(hire_deps_opencv INCLUDES ${OpenCV_INCLUDE_DIRS} LIBS ${OpenCV_LIBS})
hire_interface_dep(hire_deps_sdformat LIBS sdformat12::sdformat12)
hire_interface_dep(hire_deps_yaml LIBS yaml-cpp)
# LBFGS++ is header-only and ships no CMake config.
find_path(LBFGSPP_INCLUDE_DIR LBFGS.h PATHS /usr/include /usr/local/include PATH_SUFFIXES LBFGSpp .. REQUIRED)
hire_interface_dep(hire_deps_lbfgs INCLUDES ${LBFGSPP_INCLUDE_DIR} LIBS Eigen3::Eigen)
