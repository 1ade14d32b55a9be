# Reliability builds (docs/reliability.md): BIOAWARE_SANITIZE compiles everything with
# AddressSanitizer + UndefinedBehaviorSanitizer; BIOAWARE_FUZZ (clang) adds the libFuzzer
# targets of fuzz/ to the same tree. `make sanitize` configures such a tree in build-asan/.
option(BIOAWARE_SANITIZE "Build with -fsanitize=address,undefined (clang or gcc)" OFF)
option(BIOAWARE_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; implies coverage)" OFF)

if(BIOAWARE_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "BIOAWARE_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
endif()

if(BIOAWARE_SANITIZE)
  # Every report is fatal (the run fails); frame pointers give ASan cheap stack traces.
  set(BIOAWARE_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
      -fno-omit-frame-pointer)
  add_compile_options(${BIOAWARE_SANITIZER_FLAGS})
  add_link_options(${BIOAWARE_SANITIZER_FLAGS})
  # tests/alloc_count.cpp interposes malloc, which ASan owns: compiled out, its tests skip.
  add_compile_definitions(BIOAWARE_SANITIZE=1)
  # -O1 and line tables only: compile time matters more here than speed (CI has 2 cores);
  # asserts stay on (no NDEBUG), so Eigen's bounds checks run too.
  set(CMAKE_CXX_FLAGS_RELEASE "-O1")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    string(APPEND CMAKE_CXX_FLAGS_RELEASE " -gline-tables-only")
  endif()
endif()

if(BIOAWARE_FUZZ)
  # Coverage feedback for the fuzzers in every library; the fuzz executables link -fsanitize=fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
