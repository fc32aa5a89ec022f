# Where the data files are found at run time: <prefix>/share/iss-gnc beside the executable's <prefix>/bin, so an
# installation relocates and no source or build path is compiled in (docs/deployment.md, "Installing").
add_library(gnc_paths STATIC data_dir.cpp)
target_include_directories(gnc_paths PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/common> $<INSTALL_INTERFACE:include/iss-gnc>)
gnc_warnings(gnc_paths)
