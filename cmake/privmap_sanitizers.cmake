# Instrumented builds, off by default (docs/testing.md; scripts/build-sanitized makes one).
#
#   PRIVMAP_SANITIZE  AddressSanitizer + UndefinedBehaviorSanitizer on privmap's own code (the
#                     libraries, the executable and the tests). UBSan stops at its first report
#                     (-fno-sanitize-recover), so a finding fails the test that hit it.
#   PRIVMAP_FUZZ      coverage instrumentation for libFuzzer on the same code, and the fuzz
#                     targets of tests/fuzz/ (clang only). Usually together with PRIVMAP_SANITIZE,
#                     so that one build folder serves both the sanitized tests and the fuzzers.
#
# The options apply to this directory tree alone (a parent project keeps its own flags), and
# the third-party libraries stay as Debian built them: uninstrumented.
option(PRIVMAP_SANITIZE "Build privmap and its tests with ASan + UBSan" OFF)
option(PRIVMAP_FUZZ "Instrument privmap for libFuzzer and build tests/fuzz (clang)" OFF)

if(PRIVMAP_SANITIZE)
  # Frame pointers keep the reports' stacks whole at -O1; recover=all makes UBSan abort too.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(PRIVMAP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PRIVMAP_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Coverage counters everywhere; only the fuzz targets link libFuzzer's main (tests/fuzz/).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
