# The field-tablet app (issue 10): nothing is built here yet.
message(STATUS "tablet_app/: no sources yet (issue 10)")
