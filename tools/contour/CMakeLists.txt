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
install(TARGETS contour RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
