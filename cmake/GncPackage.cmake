# The Debian package (`cpack -G DEB`, docs/deployment.md "Installing"): everything cmake/GncInstall.cmake installs,
# under /usr with the environment files in /etc/iss-gnc as conffiles. Library dependencies come from
# dpkg-shlibdeps on the installed programs; the rest are what the programs run at run time.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME iss-gnc)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "iss-gnc flight dynamics <iss-gnc@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "ISS attitude (OPM/TCOPM) and rendezvous GN&C services over Fast DDS")
set(CPACK_PACKAGE_DESCRIPTION
    "Services (ephemeris, actuator simulator, thermal monitor, attitude and rendezvous planners, flight recorder, "
    "operator console), the ground and analysis tools, the mission configuration, QoS profiles and systemd units "
    "(iss-gnc.target), and the domain libraries with their CMake package config.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_FILE_NAME ${CPACK_PACKAGE_NAME}_${PROJECT_VERSION}_amd64)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, openssl, libjs-chart.js, passwd")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fastdds-tools")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${PROJECT_SOURCE_DIR}/deploy/systemd/postinst ${PROJECT_SOURCE_DIR}/deploy/systemd/prerm
    ${PROJECT_SOURCE_DIR}/deploy/systemd/postrm ${PROJECT_BINARY_DIR}/systemd/conffiles)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
