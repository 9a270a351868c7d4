# model_probe: one model's constraints and field values, for comparing the
# x86-64 and the arm64 build (tools/build_arm64.sh, docs/ARM.md).
add_executable(model_probe model_probe.cpp)
target_link_libraries(model_probe PRIVATE contour_core)
target_compile_options(model_probe PRIVATE -fno-exceptions)
contour_enable_warnings(model_probe)
