add_library(gnc_math STATIC rotation.cpp)
target_include_directories(gnc_math PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/common> $<INSTALL_INTERFACE:include/iss-gnc>)
target_link_libraries(gnc_math PUBLIC Eigen3::Eigen)
gnc_warnings(gnc_math)
