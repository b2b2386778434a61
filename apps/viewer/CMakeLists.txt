# `slender view`'s loopback server (cpp-httplib from Debian, which has no CMake config: its
# pkg-config flags, without which it crashes) and the page, bundled at build time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# The page: web/main.js and three.js from node_modules (scripts/install-deps.sh runs `npm ci`
# from package-lock.json) bundled by esbuild into one script, embedded into the program
# (viewer_bundle.cpp), so that the server and the mission's index.html need no file at run time
# and nothing is fetched. Without node_modules the build goes on and says so: the server then
# serves the API and a page that says the 3D view was not bundled.
set(viewer_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(bundle_js ${CMAKE_CURRENT_BINARY_DIR}/viewer.js)
set(bundle_cpp ${CMAKE_CURRENT_BINARY_DIR}/viewer_bundle.cpp)
find_program(SLENDER_NODE node)
file(GLOB web_sources CONFIGURE_DEPENDS ${viewer_dir}/web/*.js ${viewer_dir}/web/*.html ${viewer_dir}/web/*.css)
if(SLENDER_NODE AND EXISTS ${viewer_dir}/node_modules/.bin/esbuild AND EXISTS ${viewer_dir}/node_modules/three)
  add_custom_command(OUTPUT ${bundle_js}
    COMMAND ${viewer_dir}/node_modules/.bin/esbuild ${viewer_dir}/web/main.js --bundle --minify --format=iife
            --target=es2020 --log-level=warning --outfile=${bundle_js}
    DEPENDS ${web_sources} ${viewer_dir}/package-lock.json
    COMMENT "viewer: bundling the page with three.js (esbuild)")
  set(SLENDER_VIEWER_BUNDLED ON PARENT_SCOPE)
  set(bundled ON)
else()
  message(WARNING "slender: the viewer's page is NOT bundled: no node, or no apps/viewer/node_modules (run "
                  "scripts/install-deps.sh, which runs `npm ci` there). `slender view` serves the API and a page "
                  "that says so; `mission --out` writes its report without the 3D view.")
  # Another file than the bundle's, which a later configure with node_modules must still build.
  set(bundle_js ${CMAKE_CURRENT_BINARY_DIR}/viewer-not-bundled.js)
  file(WRITE ${bundle_js} "")
  set(bundled OFF)
endif()
add_custom_command(OUTPUT ${bundle_cpp}
  COMMAND ${CMAKE_COMMAND} -DJS=${bundle_js} -DHTML=${viewer_dir}/web/index.html -DBUNDLED=${bundled}
          -DOUTPUT=${bundle_cpp} -P ${viewer_dir}/embed_bundle.cmake
  DEPENDS ${bundle_js} ${viewer_dir}/web/index.html ${viewer_dir}/embed_bundle.cmake
  COMMENT "viewer: embedding the page")

add_library(slender_viewer_server STATIC server.cpp ${bundle_cpp})
target_include_directories(slender_viewer_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slender_viewer_server PUBLIC slender::net PRIVATE PkgConfig::HTTPLIB slender_build_options
                      slender_app_options)
target_compile_definitions(slender_viewer_server PUBLIC SLENDER_HAS_VIEWER=1)
