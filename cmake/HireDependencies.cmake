# Third-party dependencies, all Debian bookworm packages (scripts/install-deps lists them).
# Those of the libraries, with their interface targets hire_deps_*, are in
# HireLibraryDependencies.cmake (installed with the package); the rest serve tests and tools only.

include(HireLibraryDependencies)
find_package(Boost REQUIRED COMPONENTS unit_test_framework)
find_package(CLI11 REQUIRED)
