cmake_minimum_required(VERSION 3.25)
project(iss_gnc VERSION 0.1.0 LANGUAGES CXX)

# iss-gnc: ISS attitude (OPM/TCOPM) and rendezvous planning services.
# Domain models live in common/ as plain libraries; services/ are thin DDS shells over them.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GNC_BUILD_TESTS "Build unit and integration tests" ON)
option(GNC_BUILD_BENCH "Build benchmarks" ON)
option(GNC_WERROR "Treat warnings as errors" OFF)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GncWarnings)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Threads REQUIRED)
find_package(SQLite3 REQUIRED)

# The integration tests run on Debian's interpreter: deploy/install-deps.sh installs their modules (python3-selenium)
# as Debian packages, which a python3 earlier on PATH (pyenv, a venv) would not see.
find_program(GNC_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GNC_PYTHON)
  find_program(GNC_PYTHON NAMES python3 REQUIRED)
endif()

# Where executables land, so tests and the launcher find them in one place.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(tools)
add_subdirectory(services)
include(GncInstall)
include(GncPackage)

if(GNC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(GNC_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
