gnc_unit_test(recording_tests recording_file_test.cpp cdr_decode_test.cpp flown_trajectory_test.cpp replay_pace_test.cpp)
# gnc_idl only for encoding the fixtures as the bus does; the library under test reads with Fast CDR alone.
target_link_libraries(recording_tests PRIVATE gnc_recording gnc_idl gnc_trajectory_csv SQLite::SQLite3)
