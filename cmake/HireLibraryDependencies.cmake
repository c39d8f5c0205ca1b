# Third-party dependencies of HIRE's libraries, all Debian bookworm packages (scripts/install-deps).
# Shared by the build (cmake/HireDependencies.cmake) and the installed package (hire-config.cmake
# includes the installed copy), so a project that embeds HIRE finds the same packages and gets the
# same interface targets:
#   in the build     hire_deps_<name>  (INTERFACE libraries the modules link)
#   in the package   hire::deps_<name> (IMPORTED INTERFACE; HIRE_DEPS_IMPORTED is TRUE)
# Every third-party include directory is SYSTEM so that -Wall -Wextra applies to HIRE's code only.

macro(hire_find_dep)
  if(HIRE_DEPS_IMPORTED)
    find_dependency(${ARGN})
  else()
    find_package(${ARGN} REQUIRED)
  endif()
endmacro()

hire_find_dep(Eigen3 NO_MODULE)
hire_find_dep(Boost COMPONENTS graph serialization filesystem system)
hire_find_dep(octomap)
hire_find_dep(dynamicEDT3D)
hire_find_dep(fcl)
hire_find_dep(OpenCV COMPONENTS core imgproc features2d imgcodecs videoio)
hire_find_dep(sdformat12)
hire_find_dep(assimp)  # SDF collision meshes (COLLADA, STL, OBJ)
hire_find_dep(yaml-cpp)
hire_find_dep(nlohmann_json)
# OMPL 1.5.2's config (lower case) gives variables only, no target; OMPL_LIBRARIES names the Boost
# serialization / filesystem / system .so files, hence the Boost components above.
hire_find_dep(ompl)
# LBFGS++ is header-only and ships no CMake config.
find_path(LBFGSPP_INCLUDE_DIR LBFGS.h PATHS /usr/include /usr/local/include PATH_SUFFIXES LBFGSpp ..
          REQUIRED)

function(hire_interface_dep name)
  cmake_parse_arguments(A "" "" "INCLUDES;LIBS" ${ARGN})
  if(HIRE_DEPS_IMPORTED)
    set(_t hire::deps_${name})
    if(TARGET ${_t})  # find_package(hire) called again in the same directory
      return()
    endif()
    add_library(${_t} INTERFACE IMPORTED)
  else()
    set(_t hire_deps_${name})
    add_library(${_t} INTERFACE)
  endif()
  if(A_INCLUDES)
    target_include_directories(${_t} SYSTEM INTERFACE ${A_INCLUDES})
  endif()
  if(A_LIBS)
    target_link_libraries(${_t} INTERFACE ${A_LIBS})
  endif()
endfunction()

hire_interface_dep(ompl INCLUDES ${OMPL_INCLUDE_DIRS}
                   LIBS ${OMPL_LIBRARIES} Boost::serialization Boost::filesystem Boost::system)
hire_interface_dep(octomap INCLUDES ${OCTOMAP_INCLUDE_DIRS} ${DYNAMICEDT3D_INCLUDE_DIRS}
                   LIBS ${OCTOMAP_LIBRARIES} ${DYNAMICEDT3D_LIBRARIES})
hire_interface_dep(fcl LIBS fcl)
hire_interface_dep(opencv INCLUDES ${OpenCV_INCLUDE_DIRS} LIBS ${OpenCV_LIBS})
hire_interface_dep(sdformat LIBS sdformat12::sdformat12)
hire_interface_dep(assimp LIBS assimp::assimp)
hire_interface_dep(yaml LIBS yaml-cpp)
hire_interface_dep(lbfgs INCLUDES ${LBFGSPP_INCLUDE_DIR} LIBS Eigen3::Eigen)
