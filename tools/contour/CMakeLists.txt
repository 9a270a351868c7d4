add_executable(contour
    command_line.cpp
    georef_command.cpp
    main.cpp
    model_command.cpp
    vectorize_command.cpp
)
target_link_libraries(contour PRIVATE contour_core)
target_compile_options(contour PRIVATE -fno-exceptions)
contour_enable_warnings(contour)
if(CONTOUR_BUILD_CAPTURE)  # `contour capture` (issue 9)
  target_sources(contour PRIVATE capture_command.cpp)
  target_link_libraries(contour PRIVATE contour_capture)
  target_compile_definitions(contour PRIVATE CONTOUR_WITH_CAPTURE=1)
endif()
install(TARGETS contour RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
