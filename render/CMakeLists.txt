# solobench_render: scene extraction (model + state -> primitives), testable without GL.
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(solobench_render ${RENDER_SOURCES})
target_include_directories(solobench_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(solobench_render PUBLIC solobench_sim)
