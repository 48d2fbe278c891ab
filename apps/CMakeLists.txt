# apps/: the bioloc command-line tool. Thin: parse, call the libraries, print.
find_package(CLI11 REQUIRED)
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bioloc ${app_sources})
target_link_libraries(bioloc PRIVATE bioloc_frontend bioloc_maps bioloc_core CLI11::CLI11
                                     nlohmann_json::nlohmann_json)
bioloc_set_warnings(bioloc)
# Installed beside its libraries: <prefix>/bin/bioloc finds <prefix>/lib/libbioloc_*.so.
set_target_properties(bioloc PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# compare draws its figures with the repository's plotting script.
target_compile_definitions(bioloc PRIVATE BIOLOC_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
