# solobench_train: ARS training of "tg" (PMTG) locomotion policies (the backend is in harness/policy).
file(GLOB TRAIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(solobench_train ${TRAIN_SOURCES})
solobench_precompile(solobench_train)
target_include_directories(solobench_train PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(solobench_train PUBLIC solobench_policy solobench_episode solobench_metrics
                                       Threads::Threads)
