# HTTP from Debian's cpp-httplib (compiled library); the page's chart library is Debian's libjs-chart.js.
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
add_executable(gnc-console main.cpp console_service.cpp console_http.cpp console_restore.cpp live_feed.cpp)
target_link_libraries(gnc-console PRIVATE gnc_runtime gnc_console gnc_recording PkgConfig::CPP_HTTPLIB)
gnc_warnings(gnc-console)
