# frontend/: sensor-data readers and writers (CARMEN logs, TUM trajectories, case
# directories). PCL code lives here too, behind PCL-free headers.
bioloc_add_library(bioloc_frontend frontend)
target_link_libraries(bioloc_frontend PUBLIC bioloc_maps bioloc_core
                      PUBLIC nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB yaml-cpp)
