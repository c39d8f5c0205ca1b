# A program that embeds HIRE, built against the *installed* package only (not part of HIRE's build):
#   cmake --install <hire-build> --prefix <prefix>
#   cmake -S demos/embed -B build-embed -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build-embed
#   build-embed/embed_hire
# scripts/check-install does all of this.
cmake_minimum_required(VERSION 3.16)
project(embed_hire LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Finds HIRE and, through it, OMPL, OctoMap, FCL, OpenCV, ... (the hire::* targets carry them).
find_package(hire 0.1 REQUIRED)

add_executable(embed_hire embed_hire.cpp)
target_link_libraries(embed_hire PRIVATE hire::hire)  # C++17 comes with the target
