# The camera layer (issue 9): nothing is built here yet.
message(STATUS "capture/: no sources yet (issue 9)")
