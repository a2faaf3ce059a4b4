# Fuzz harnesses (docs/hardening.md). Each harness is one LLVMFuzzerTestOneInput
# in <name>_fuzz.cpp with its minimised corpus in corpus/<name>/:
#  - always: fuzz_replay_<name>, the harness with a small main that feeds it
#    every corpus file, run by ctest as fuzz.replay.<name> (any compiler);
#  - with -DUNPILE_BUILD_FUZZERS=ON (clang): fuzz_<name>, the libFuzzer program.
set(unpile_fuzz_harnesses
  scene_reader unpile::io
  hull unpile::geometry
  sat unpile::geometry
  contacts unpile::contacts
  statics unpile::decision
  cloud_reader unpile::sensing)

while(unpile_fuzz_harnesses)
  list(POP_FRONT unpile_fuzz_harnesses name library)
  add_library(fuzz_harness_${name} OBJECT ${name}_fuzz.cpp)  # compiled once for both programs
  target_link_libraries(fuzz_harness_${name} PRIVATE ${library})
  add_executable(fuzz_replay_${name} replay_main.cpp $<TARGET_OBJECTS:fuzz_harness_${name}>)
  target_link_libraries(fuzz_replay_${name} PRIVATE ${library})
  add_test(NAME fuzz.replay.${name} COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(UNPILE_BUILD_FUZZERS)
    add_executable(fuzz_${name} $<TARGET_OBJECTS:fuzz_harness_${name}>)
    target_link_libraries(fuzz_${name} PRIVATE ${library})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endwhile()
