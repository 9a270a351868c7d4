# Sources of the normals module (paths relative to libcontour/).
target_sources(contour_core PRIVATE
)
