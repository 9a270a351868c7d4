# Installs the core (static, C++), the C ABI (shared) and a package config so
# that a consumer's find_package(contour) yields contour::core and contour::contour.
include(CMakePackageConfigHelpers)

install(TARGETS contour_core contour_capi EXPORT contourTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY libcontour/include/contour DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES capi/include/contour.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT contourTargets NAMESPACE contour:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/contour)

configure_package_config_file(cmake/contourConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/contourConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/contour)
# 0.x: every minor release may change the ABI, so only the same minor is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/contourConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/contourConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/contourConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/contour)
