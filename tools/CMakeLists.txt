add_subdirectory(analyze)
add_subdirectory(replay)
