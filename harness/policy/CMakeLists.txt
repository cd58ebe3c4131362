# solobench_policy: the policy backends together (backends.h): "pd_hold" and "replay" (stand-ins),
# "onnx" (the policy manifest, the observation builder, an ONNX reader and evaluator on Debian's
# libonnx-dev protobuf types + Eigen) and "tg" (the project's trained gait policies).
find_package(Protobuf REQUIRED)
find_package(ONNX REQUIRED)
file(GLOB POLICY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(solobench_policy ${POLICY_SOURCES})
solobench_precompile(solobench_policy)
target_include_directories(solobench_policy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(solobench_policy PUBLIC solobench_episode solobench_metrics onnx_proto
                                         protobuf::libprotobuf)
target_compile_definitions(solobench_policy PUBLIC ONNX_ML=1 ONNX_NAMESPACE=onnx)
