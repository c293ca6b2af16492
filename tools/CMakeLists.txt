# tools/: standalone helpers over the libraries (benchmarks, emulators, log inspection).
add_executable(talus-rt-latency rt_latency.cpp)
target_link_libraries(talus-rt-latency PRIVATE talus_platform)

add_executable(talus-log talus_log.cpp)
target_link_libraries(talus-log PRIVATE talus_platform)

if(TALUS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_executive bench_executive.cpp)
  target_link_libraries(bench_executive PRIVATE talus_platform benchmark::benchmark)
endif()

set_target_properties(talus-rt-latency talus-log PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(talus-pcap-info pcap_info.cpp)
target_link_libraries(talus-pcap-info PRIVATE talus_drivers)
set_target_properties(talus-pcap-info PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
if(TALUS_BUILD_BENCHMARKS)
  add_executable(bench_drivers bench_drivers.cpp)
  target_link_libraries(bench_drivers PRIVATE talus_drivers benchmark::benchmark)
  target_compile_definitions(bench_drivers PRIVATE TALUS_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
endif()
if(TALUS_BUILD_BENCHMARKS)
  find_package(octomap REQUIRED)  # the long-range layer's yardstick
  add_executable(bench_nav bench_nav.cpp)
  target_link_libraries(bench_nav PRIVATE talus_nav talus_drivers benchmark::benchmark octomap)
  target_compile_definitions(bench_nav PRIVATE TALUS_DEFAULT_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  add_executable(bench_planning bench_planning.cpp)
  target_link_libraries(bench_planning PRIVATE talus_nav benchmark::benchmark)
  add_executable(bench_raycast bench_raycast.cpp)
  target_link_libraries(bench_raycast PRIVATE talus_platform benchmark::benchmark)
endif()

# talus-eval: perception scored against labelled data, missions tabled (tools/eval/).
add_library(talus_eval STATIC eval/ground_score.cpp eval/traversability_score.cpp eval/error_map.cpp
                              eval/mission_table.cpp)
target_link_libraries(talus_eval PUBLIC talus_platform)
add_executable(talus-eval eval/talus_eval.cpp)
target_link_libraries(talus-eval PRIVATE talus_eval talus_platform)
set_target_properties(talus-eval PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# talus-drive-emulator: emulated CiA 402 drives behind a software slcan adapter, for benches.
add_executable(talus-drive-emulator drive_emulator.cpp)
target_link_libraries(talus-drive-emulator PRIVATE talus_platform)
set_target_properties(talus-drive-emulator PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
