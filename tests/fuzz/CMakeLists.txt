# libFuzzer targets (clang, preset "fuzz"). Each also runs as a short ctest under label
# "fuzz" so CI exercises it: a fixed number of runs from a seed corpus, deterministic.
if(NOT TALUS_FUZZ)
  return()
endif()

# talus_fuzz_target(NAME SOURCE file.cpp LIBS lib ... [RUNS n] [CORPUS dir])
# CORPUS: a directory of seed inputs beside this file. They are passed as -seed_inputs, so
# libFuzzer reads them but keeps what it finds in memory: the source tree stays clean and
# every run starts from the same corpus.
function(talus_fuzz_target name)
  cmake_parse_arguments(F "" "SOURCE;RUNS;CORPUS" "LIBS" ${ARGN})
  if(NOT F_RUNS)
    set(F_RUNS 200000)
  endif()
  add_executable(${name} ${F_SOURCE})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  set(seed_option "")
  if(F_CORPUS)
    file(GLOB seeds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${F_CORPUS}/*)
    list(JOIN seeds "," seed_list)
    set(seed_option "-seed_inputs=${seed_list}")
  endif()
  add_test(NAME ${name} COMMAND ${name} -runs=${F_RUNS} -seed=1 -max_len=4096 ${seed_option})
  set_tests_properties(${name} PROPERTIES LABELS "fuzz")
endfunction()

talus_fuzz_target(log_reader_fuzz SOURCE log_reader_fuzz.cpp LIBS talus_rt CORPUS corpus/log_reader)
talus_fuzz_target(odometry_datagram_fuzz SOURCE odometry_datagram_fuzz.cpp LIBS talus_drivers)
talus_fuzz_target(vlp16_decoder_fuzz SOURCE vlp16_decoder_fuzz.cpp LIBS talus_drivers CORPUS corpus/vlp16_decoder)
talus_fuzz_target(pcap_reader_fuzz SOURCE pcap_reader_fuzz.cpp LIBS talus_drivers CORPUS corpus/pcap_reader)
talus_fuzz_target(pcd_reader_fuzz SOURCE pcd_reader_fuzz.cpp LIBS talus_drivers CORPUS corpus/pcd_reader)
talus_fuzz_target(stl_bounds_fuzz SOURCE stl_bounds_fuzz.cpp LIBS talus_platform CORPUS corpus/stl_bounds)
talus_fuzz_target(slcan_decoder_fuzz SOURCE slcan_decoder_fuzz.cpp LIBS talus_drivers CORPUS corpus/slcan_decoder)
talus_fuzz_target(cia402_master_fuzz SOURCE cia402_master_fuzz.cpp LIBS talus_drivers RUNS 20000 CORPUS corpus/cia402_master)
talus_fuzz_target(can_records_fuzz SOURCE can_records_fuzz.cpp LIBS talus_drivers RUNS 200000)
talus_fuzz_target(body_velocity_fuzz SOURCE body_velocity_fuzz.cpp LIBS talus_drivers)
