# libFuzzer harnesses of the MCAP reader and the JSON loaders (issue 6 item 3). Built only with
# -DFLIGHT_FUZZ=ON and clang++ (deploy/fuzz.sh configures build-fuzz so); the corpora in
# corpus/<target>/ are replayed in CI by tests/fuzz_corpus without any sanitizer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FLIGHT_FUZZ needs clang++ (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# The code under test gets coverage instrumentation and the sanitizers; the harnesses link the
# libFuzzer driver. UBSan aborts on the first finding so the fuzzer records it as a crash.
set(flight_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
foreach(library flight_mcap flight_common autopilot_core)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link ${flight_fuzz_sanitizers})
endforeach()

function(flight_fuzzer name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${flight_fuzz_sanitizers})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${flight_fuzz_sanitizers})
  flight_warnings(${name})
endfunction()

flight_fuzzer(mcap_fuzz mcap_fuzz.cpp flight_mcap)
flight_fuzzer(json_fuzz json_fuzz.cpp flight_common autopilot_core)

# Writes the MCAP seeds (small recordings by the project's Writer, plus hand-made transparent
# ones) into a folder: deploy/fuzz.sh runs it when the corpus has no seeds yet.
add_executable(make_mcap_seeds make_mcap_seeds.cpp)
target_link_libraries(make_mcap_seeds PRIVATE flight_mcap)
target_compile_options(make_mcap_seeds PRIVATE ${flight_fuzz_sanitizers})
target_link_options(make_mcap_seeds PRIVATE ${flight_fuzz_sanitizers})
flight_warnings(make_mcap_seeds)
