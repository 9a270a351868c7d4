# Sources of the georef module (paths relative to libcontour/).
target_sources(contour_core PRIVATE
    src/georef/affine_fit.cpp
    src/georef/georeference.cpp
    src/georef/hartley_normalisation.cpp
    src/georef/image_fit.cpp
    src/georef/json_parser.cpp
    src/georef/point_set_checks.cpp
    src/georef/projective_fit.cpp
    src/georef/similarity_fit.cpp
    src/georef/sketch_frame.cpp
    src/georef/sketch_json.cpp
)
