# One process per folder (DESIGN §2); each is a thin DDS shell over the libraries in common/.
add_subdirectory(ephemeris)
add_subdirectory(ground)
