# Sources of the io module (paths relative to libcontour/).
target_sources(contour_core PRIVATE
)
