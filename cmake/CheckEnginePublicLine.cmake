# The engine's public line (engine/CMakeLists.txt): fails when a source file outside engine/
# includes one of its internals. Run as `cmake -DROOT=<source dir> -P CheckEnginePublicLine.cmake`.
#
# Rules, for every .cpp/.hpp/.h/.cc/.c file under ROOT outside engine/:
#   - no #include of "engine/internal/..." anywhere;
#   - no #include of "internal/..." outside tests/: that spelling reaches the internals through the
#     vibrogas_engine_internals target (engine/ as an include dir), which only the tests of the
#     internals and the benchmarks link.
# Build trees inside ROOT (a folder holding CMakeCache.txt) and .git are skipped.
if(NOT ROOT)
  message(FATAL_ERROR "CheckEnginePublicLine: pass -DROOT=<source dir>")
endif()

file(GLOB top RELATIVE ${ROOT} ${ROOT}/*)
set(violations "")
foreach(entry IN LISTS top)
  if(entry STREQUAL "engine" OR entry STREQUAL ".git" OR NOT IS_DIRECTORY ${ROOT}/${entry}
     OR EXISTS ${ROOT}/${entry}/CMakeCache.txt)
    continue()
  endif()
  file(GLOB_RECURSE sources RELATIVE ${ROOT} ${ROOT}/${entry}/*.cpp ${ROOT}/${entry}/*.hpp
       ${ROOT}/${entry}/*.h ${ROOT}/${entry}/*.cc ${ROOT}/${entry}/*.c)
  foreach(file IN LISTS sources)
    file(STRINGS ${ROOT}/${file} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<](engine/)?internal/")
    foreach(line IN LISTS lines)
      if(line MATCHES "[\"<]engine/internal/" OR NOT entry STREQUAL "tests")
        string(STRIP "${line}" line)
        list(APPEND violations "${file}: ${line}")
      endif()
    endforeach()
  endforeach()
endforeach()

if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "engine internals included outside engine/ (use the public headers in engine/, "
                      "engine/kernels/ or engine/observables/, or extend the World's API):\n  ${text}")
endif()
message(STATUS "engine public line holds")
