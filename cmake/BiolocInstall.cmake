# Install rules and the CMake package: `cmake --install build --prefix P`, then in another
# project `find_package(bioloc CONFIG REQUIRED)` and `target_link_libraries(x bioloc::core)`
# (or bioloc::maps, bioloc::frontend). docs/LIBRARY.md shows a consumer.
include(CMakePackageConfigHelpers)

get_property(bioloc_libraries GLOBAL PROPERTY BIOLOC_LIBRARIES)
install(TARGETS ${bioloc_libraries} EXPORT bioloc-targets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The bag backend that libbioloc_frontend opens (frontend/CMakeLists.txt): where it looks for
# it, <libdir>/bioloc. Exported as bioloc::rosbag_backend, a module (not for linking).
if(TARGET bioloc_rosbag)
  install(TARGETS bioloc_rosbag EXPORT bioloc-targets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/bioloc)
endif()
foreach(folder core maps frontend)
  if(TARGET bioloc_${folder})
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endforeach()

set(bioloc_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/bioloc)
install(EXPORT bioloc-targets NAMESPACE bioloc:: DESTINATION ${bioloc_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/bioloc-config.cmake.in
                              ${PROJECT_BINARY_DIR}/bioloc-config.cmake
                              INSTALL_DESTINATION ${bioloc_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/bioloc-config-version.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/bioloc-config.cmake
              ${PROJECT_BINARY_DIR}/bioloc-config-version.cmake
        DESTINATION ${bioloc_cmake_dir})

if(TARGET bioloc)
  install(TARGETS bioloc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # compare draws its figures with these scripts; it finds them at <prefix>/share/bioloc.
  install(FILES ${PROJECT_SOURCE_DIR}/scripts/plot_compare.py ${PROJECT_SOURCE_DIR}/scripts/plot_case.py
          DESTINATION ${CMAKE_INSTALL_DATADIR}/bioloc/scripts)
endif()
