# libFuzzer targets for the input readers (scripts/fuzz builds and runs them).
# Each writes the input to a file and reads it back through the public reader:
# an InputError is the expected answer to bad input; anything else - a crash,
# a hang, a sanitizer report, another exception - is a finding.
foreach(target fuzz_mesh_loader fuzz_waveforms fuzz_study fuzz_checkpoint)
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE kneewear)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
