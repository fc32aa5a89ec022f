# One process per folder (DESIGN §2); each is a thin DDS shell over the libraries in common/.
