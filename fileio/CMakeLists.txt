# Atomic file writing (temporary name with O_EXCL, then rename), the one writer app/ and render/
# both use for every file the program writes. Knows nothing of the engine, GL or the command line.
add_library(vibrogas_fileio STATIC atomic_file.cpp)
target_include_directories(vibrogas_fileio PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vibrogas_fileio PRIVATE vibrogas_warnings)
