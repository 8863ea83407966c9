# Writes app/version.hpp with the git revision of the source tree at *build* time, so a manifest
# never names a stale revision (configure runs once; commits and edits happen between builds).
# Run as a script: cmake -DSOURCE_DIR=... -DINPUT=... -DOUTPUT=... -DPROJECT_VERSION=... -P GitRevision.cmake
# configure_file rewrites OUTPUT only when its text changes, so an unchanged revision rebuilds nothing.
execute_process(
  COMMAND git -C ${SOURCE_DIR} describe --always --dirty --abbrev=12
  OUTPUT_VARIABLE VIBROGAS_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT VIBROGAS_GIT_REVISION)
  set(VIBROGAS_GIT_REVISION "unknown")  # not a git checkout (a source tarball)
endif()
configure_file(${INPUT} ${OUTPUT} @ONLY)
