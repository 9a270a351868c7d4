# Sources of the io module (paths relative to libcontour/).
target_sources(contour_core PRIVATE
    src/io/csv_format.cpp
    src/io/csv_scanner.cpp
    src/io/lines_csv.cpp
    src/io/normals_csv.cpp
    src/io/pins_csv.cpp
    src/io/polyline_csv.cpp
    src/io/polyline_table.cpp
)
