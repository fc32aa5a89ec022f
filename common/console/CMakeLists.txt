# What the operator console shows and accepts (docs/console.md): the view model built from bus samples, the
# decimated SSV curves and the page's command requests. IDL types only, no DDS, no clock.
add_library(gnc_console STATIC console_model.cpp decimated_series.cpp command_request.cpp)
target_include_directories(gnc_console PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/common> $<INSTALL_INTERFACE:include/iss-gnc>)
target_link_libraries(gnc_console PUBLIC gnc_ground_format gnc_frames gnc_thermal nlohmann_json::nlohmann_json)
gnc_warnings(gnc_console)
