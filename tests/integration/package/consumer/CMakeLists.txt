# A program outside the project that uses the installed domain libraries through find_package(iss-gnc), as a
# flight-dynamics team's own tool would (built and run by test_package.py against the unpacked package).
cmake_minimum_required(VERSION 3.25)
project(iss_gnc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(iss-gnc 0.1 REQUIRED)
add_executable(eclipse_fraction eclipse_fraction.cpp)
# gnc_maneuver brings the whole planning chain (Ipopt included): its link proves the exported dependencies.
target_link_libraries(eclipse_fraction PRIVATE iss-gnc::gnc_config iss-gnc::gnc_maneuver)
