# Sources of the pipeline module (paths relative to libcontour/).
target_sources(contour_core PRIVATE
    src/pipeline/model_pipeline.cpp
)
