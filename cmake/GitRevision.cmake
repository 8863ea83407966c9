# Records the git revision at configure time for run manifests (falls back to "unknown" outside git).
execute_process(
  COMMAND git -C ${CMAKE_SOURCE_DIR} describe --always --dirty --abbrev=12
  OUTPUT_VARIABLE VIBROGAS_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT VIBROGAS_GIT_REVISION)
  set(VIBROGAS_GIT_REVISION "unknown")
endif()
