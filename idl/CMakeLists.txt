# IDL type support, generated at build time by fastddsgen into the build tree (never committed).
# One custom command for all IDL files: fastddsgen regenerates every #included file, so running it per file
# in parallel would race on the shared outputs.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(GNC_IDL_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/gnc_common.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/gnc_ephemeris.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/gnc_attitude.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/gnc_thermal.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/gnc_ground.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/gnc_plan.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/gnc_health.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/gnc_rendezvous.idl
)

set(GNC_IDL_OUT ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(GNC_IDL_TYPE_SOURCES "")
set(GNC_IDL_PUBSUB_SOURCES "")
set(GNC_IDL_HEADERS "")
foreach(idl ${GNC_IDL_FILES})
  get_filename_component(stem ${idl} NAME_WE)
  list(APPEND GNC_IDL_TYPE_SOURCES ${GNC_IDL_OUT}/${stem}.cxx)
  list(APPEND GNC_IDL_PUBSUB_SOURCES ${GNC_IDL_OUT}/${stem}PubSubTypes.cxx)
  list(APPEND GNC_IDL_HEADERS ${GNC_IDL_OUT}/${stem}.h ${GNC_IDL_OUT}/${stem}PubSubTypes.h)
endforeach()

add_custom_command(
  OUTPUT ${GNC_IDL_TYPE_SOURCES} ${GNC_IDL_PUBSUB_SOURCES} ${GNC_IDL_HEADERS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GNC_IDL_OUT} ${CMAKE_CURRENT_BINARY_DIR}/tmp
  COMMAND ${FASTDDSGEN} -cs -replace -d ${GNC_IDL_OUT} -t ${CMAKE_CURRENT_BINARY_DIR}/tmp
          -I ${CMAKE_CURRENT_SOURCE_DIR} ${GNC_IDL_FILES}
  DEPENDS ${GNC_IDL_FILES}
  COMMENT "fastddsgen: generating DDS type support for ${GNC_IDL_FILES}"
  VERBATIM)

# Generated code is kept out of the project's warning set (it has old-style casts under stricter flags).
# The types and their CDR encoding alone (Fast CDR, no DDS): what an offline reader of a recording links.
add_library(gnc_idl_types STATIC ${GNC_IDL_TYPE_SOURCES})
target_include_directories(gnc_idl_types SYSTEM PUBLIC ${GNC_IDL_OUT})
target_link_libraries(gnc_idl_types PUBLIC fastcdr)
set_target_properties(gnc_idl_types PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Their DDS type support (TopicDataType): what a participant registers.
add_library(gnc_idl STATIC ${GNC_IDL_PUBSUB_SOURCES})
target_link_libraries(gnc_idl PUBLIC gnc_idl_types fastrtps fastcdr)
set_target_properties(gnc_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
