# The one way vibrogas compiles files into its binary (so the installed program needs no source
# tree): the shaders and colourmaps (render/cmake/embed_files.cmake) and the explorer's browser page
# (app/explore/web/embed_page.cmake) both call these from their `cmake -P` scripts.

# vg_embed_bytes(PATH BYTES_VAR SIZE_VAR): the bytes of PATH as the body of a C array initialiser
# ("0x2f,0x2a,... 0x00": a NUL is appended, so text is also a C string) and the file's size.
function(vg_embed_bytes path bytes_var size_var)
  file(READ ${path} hex HEX)
  string(LENGTH "${hex}" hex_len)
  math(EXPR size "${hex_len} / 2")
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
  set(${bytes_var} "${bytes} 0x00" PARENT_SCOPE)
  set(${size_var} ${size} PARENT_SCOPE)
endfunction()

# vg_write_generated(OUT TEXT): writes OUT, touching it only when TEXT changed (no needless rebuild).
function(vg_write_generated out text)
  file(WRITE ${out}.tmp "${text}")
  file(COPY_FILE ${out}.tmp ${out} ONLY_IF_DIFFERENT)
  file(REMOVE ${out}.tmp)
endfunction()
