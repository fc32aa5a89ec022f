# The installed product (docs/deployment.md, "Installing"): the programs in bin/, their data files in
# share/iss-gnc/ (found at run time from the executable's own directory: common/paths), the systemd units, and the
# DDS-free domain libraries with their headers and an exported package config (find_package(iss-gnc)).
# Documentation under the package's name (iss-gnc), not the CMake project's (iss_gnc).
set(CMAKE_INSTALL_DOCDIR share/doc/iss-gnc)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(GNC_DATA_SUBDIR ${CMAKE_INSTALL_DATADIR}/iss-gnc)

# The build tree mirrors the install layout: build/share/iss-gnc/<entry> links to the sources, so a program in
# build/bin finds its data as an installed one does, and an edit to deploy/ is seen without a rebuild.
set(GNC_DATA_STAGE ${PROJECT_BINARY_DIR}/share/iss-gnc)
file(MAKE_DIRECTORY ${GNC_DATA_STAGE}/console)
foreach(entry config dds graph launch scenarios security)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/deploy/${entry} ${GNC_DATA_STAGE}/${entry} SYMBOLIC)
endforeach()
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/services/console/web ${GNC_DATA_STAGE}/console/web SYMBOLIC)

# Programs: the services, the ground and analysis tools, the launcher and the PKI maker.
install(TARGETS gnc-ephemeris gnc-actuator-sim gnc-thermal-monitor gnc-attitude-planner gnc-rendezvous-planner
                gnc-record gnc-console gnc-ground gnc-analyze gnc-replay
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS deploy/gnc-launch DESTINATION ${CMAKE_INSTALL_BINDIR})
install(CODE "file(CREATE_LINK ../${GNC_DATA_SUBDIR}/security/make-pki.sh
                   \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/gnc-make-pki SYMBOLIC)")

# Data: the mission file, the QoS profiles, the graph and topology, the launcher's placement, the scenarios, the
# PKI scripts, the console's page and the IDL of every topic (for other DDS programs to generate their types).
install(FILES deploy/config/iss.json DESTINATION ${GNC_DATA_SUBDIR}/config)
install(FILES deploy/dds/profiles.xml DESTINATION ${GNC_DATA_SUBDIR}/dds)
install(FILES deploy/graph/default.json deploy/graph/topology.json deploy/graph/README.md DESTINATION ${GNC_DATA_SUBDIR}/graph)
install(FILES deploy/launch/placement.py deploy/launch/graph_args.py DESTINATION ${GNC_DATA_SUBDIR}/launch)
install(PROGRAMS deploy/scenarios/default.sh DESTINATION ${GNC_DATA_SUBDIR}/scenarios)
install(FILES deploy/scenarios/scenario_events.py DESTINATION ${GNC_DATA_SUBDIR}/scenarios)
install(PROGRAMS deploy/security/make-pki.sh DESTINATION ${GNC_DATA_SUBDIR}/security)
install(FILES deploy/security/make_permissions.py deploy/security/README.md DESTINATION ${GNC_DATA_SUBDIR}/security)
install(DIRECTORY services/console/web/ DESTINATION ${GNC_DATA_SUBDIR}/console/web)
install(DIRECTORY idl/ DESTINATION ${GNC_DATA_SUBDIR}/idl FILES_MATCHING PATTERN "*.idl")
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# systemd: the template unit and the PKI unit from deploy/systemd, the target, the ordering drop-ins and the
# per-service environment files made from the graph file. The installed clock runs in real time (time scale 1);
# the launcher's default graph runs lockstep time as fast as the services go.
set(GNC_UNITS_DIR ${PROJECT_BINARY_DIR}/systemd)
add_custom_command(
  OUTPUT ${GNC_UNITS_DIR}/iss-gnc.target
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${GNC_UNITS_DIR}
  COMMAND ${GNC_PYTHON} ${PROJECT_SOURCE_DIR}/deploy/systemd/make_units.py --graph ${PROJECT_SOURCE_DIR}/deploy/graph/default.json
          --out ${GNC_UNITS_DIR} --set ephemeris.time-scale=1
  DEPENDS ${PROJECT_SOURCE_DIR}/deploy/systemd/make_units.py ${PROJECT_SOURCE_DIR}/deploy/graph/default.json
  COMMENT "systemd target and environment files from deploy/graph/default.json")
add_custom_target(gnc_systemd_units ALL DEPENDS ${GNC_UNITS_DIR}/iss-gnc.target)
install(CODE "set(GNC_UNITS_DIR \"${GNC_UNITS_DIR}\")
              set(GNC_UNIT_SOURCES \"${PROJECT_SOURCE_DIR}/deploy/systemd\")
              set(GNC_BINDIR \"${CMAKE_INSTALL_BINDIR}\")
              set(GNC_DOCDIR \"${CMAKE_INSTALL_DOCDIR}\")")
install(SCRIPT cmake/GncInstallUnits.cmake)

# Libraries: the domain models, which touch no DDS (the bus and the service runtime stay inside the programs; other
# DDS programs use the IDL above). Static, with their headers under include/iss-gnc/.
set(GNC_EXPORTED_LIBRARIES
    gnc_math gnc_snapshot gnc_paths gnc_frames gnc_ephemeris gnc_thermal gnc_config gnc_trajectory gnc_trajectory_csv
    gnc_spacecraft gnc_planning_eigenaxis gnc_planning_optimal gnc_maneuver gnc_lockstep gnc_rendezvous
    gnc_rendezvous_case)
install(TARGETS ${GNC_EXPORTED_LIBRARIES} EXPORT iss-gnc-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(dir math snapshot paths frames ephemeris thermal config trajectory spacecraft planning maneuver lockstep rendezvous)
  install(DIRECTORY common/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/iss-gnc/${dir} FILES_MATCHING PATTERN "*.hpp")
endforeach()
set(GNC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/iss-gnc)
install(EXPORT iss-gnc-targets NAMESPACE iss-gnc:: DESTINATION ${GNC_CMAKE_DIR})
configure_package_config_file(cmake/iss-gnc-config.cmake.in ${PROJECT_BINARY_DIR}/iss-gnc-config.cmake
                              INSTALL_DESTINATION ${GNC_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/iss-gnc-config-version.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/iss-gnc-config.cmake ${PROJECT_BINARY_DIR}/iss-gnc-config-version.cmake
        DESTINATION ${GNC_CMAKE_DIR})
