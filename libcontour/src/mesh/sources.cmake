# Sources of the mesh module (paths relative to libcontour/).
target_sources(contour_core PRIVATE
)
