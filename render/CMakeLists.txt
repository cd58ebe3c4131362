# solobench_render: scene extraction (model + state -> primitives), testable without GL, and
# the headless drawing of it: an OSMesa (llvmpipe) GL 3.3 core rasterizer, cameras, PNG stills,
# ffmpeg-piped MP4/GIF and episode replays.
find_package(PkgConfig REQUIRED)
# OSMesa alone: adding libGL/libOpenGL to the link makes glGetString return NULL
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(solobench_render ${RENDER_SOURCES})
solobench_precompile(solobench_render)
target_include_directories(solobench_render PUBLIC ${PROJECT_SOURCE_DIR})
# solobench_episode is defined after render/; CMake resolves the name at generate time
target_link_libraries(solobench_render PUBLIC solobench_sim solobench_episode
                                         solobench_metrics
                                       PRIVATE PkgConfig::OSMESA PNG::PNG)
