# explore --serve (issue 16): the HTTP API and security model over raw sockets (Python's standard
# library), and the page in headless Chromium over the DevTools protocol (Node's built-in WebSocket,
# no npm package). Label "render": the server draws with OSMesa. The browser test exits 77 (a skip)
# where /usr/bin/chromium is missing; VIBROGAS_REQUIRE_RENDER=1 makes that a failure.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(NODE_EXECUTABLE node)
set(SERVE_OUT ${CMAKE_CURRENT_BINARY_DIR}/output)
add_test(NAME explore_serve_api
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/serve_api_test.py $<TARGET_FILE:vibrogas>
          ${PROJECT_SOURCE_DIR}/assets/presets/default.toml ${SERVE_OUT}/api)
set_tests_properties(explore_serve_api PROPERTIES LABELS render TIMEOUT 600)
add_test(NAME explore_serve_collapse
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/serve_collapse_test.py $<TARGET_FILE:vibrogas>
          ${PROJECT_SOURCE_DIR}/assets/presets/default.toml ${SERVE_OUT}/collapse)
set_tests_properties(explore_serve_collapse PROPERTIES LABELS render TIMEOUT 300)
if(NODE_EXECUTABLE)
  add_test(NAME explore_serve_browser
    COMMAND ${NODE_EXECUTABLE} --experimental-websocket ${CMAKE_CURRENT_SOURCE_DIR}/serve_browser_test.mjs
            $<TARGET_FILE:vibrogas> ${PROJECT_SOURCE_DIR}/assets/presets/default.toml ${SERVE_OUT}/browser)
else()
  add_test(NAME explore_serve_browser COMMAND ${Python3_EXECUTABLE} -c
    "import os, sys; print('SKIP: no node (Node.js 20+) to drive Chromium'); sys.exit(1 if os.environ.get('VIBROGAS_REQUIRE_RENDER') == '1' else 77)")
endif()
set_tests_properties(explore_serve_browser PROPERTIES LABELS render TIMEOUT 300 SKIP_RETURN_CODE 77)
