# Sources of the model module (paths relative to libcontour/).
target_sources(contour_core PRIVATE
)
