# The live page: web/ bundled by esbuild into ${CMAKE_BINARY_DIR}/web (index.html, app.js, the
# stylesheets, ELK's layout worker), part of the default build when node and npm are found.
# `npm ci` installs the packages pinned by package-lock.json into ${CMAKE_BINARY_DIR}/web-npm the
# first time and again only when package.json or the lock file changed; bundling needs no network.
find_program(NODE_EXECUTABLE node)
find_program(NPM_EXECUTABLE npm)
set(COHORT_WEB_DIR ${CMAKE_BINARY_DIR}/web CACHE INTERNAL "the built live page")
set(COHORT_WEB_NPM ${CMAKE_BINARY_DIR}/web-npm CACHE INTERNAL "npm ci of web/package-lock.json")
if(NOT NODE_EXECUTABLE OR NOT NPM_EXECUTABLE)
  message(WARNING "cohort: node or npm not found (node='${NODE_EXECUTABLE}', npm='${NPM_EXECUTABLE}'): "
                  "the live page (web/) is not built, `cohort run --live` has no page to serve, and "
                  "the web tests fail. `make deps` installs them (Debian: nodejs, npm).")
  return()
endif()

set(npm_dir ${COHORT_WEB_NPM})
set(npm_stamp ${npm_dir}/npm-ci.stamp)
file(MAKE_DIRECTORY ${npm_dir})
add_custom_command(
  OUTPUT ${npm_stamp}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/package.json
          ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json ${npm_dir}
  COMMAND ${NPM_EXECUTABLE} ci --ignore-scripts --no-audit --no-fund --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${npm_stamp}
  WORKING_DIRECTORY ${npm_dir}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "web: npm ci (the packages pinned by web/package-lock.json) in ${npm_dir}"
  VERBATIM)

file(GLOB web_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js)
set(web_outputs ${COHORT_WEB_DIR}/index.html ${COHORT_WEB_DIR}/app.js ${COHORT_WEB_DIR}/style.css
                ${COHORT_WEB_DIR}/uPlot.min.css ${COHORT_WEB_DIR}/elk-worker.min.js)
add_custom_command(
  OUTPUT ${web_outputs}
  COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs --modules ${npm_dir}/node_modules
          --out ${COHORT_WEB_DIR}
  DEPENDS ${npm_stamp} ${CMAKE_CURRENT_SOURCE_DIR}/build.mjs ${CMAKE_CURRENT_SOURCE_DIR}/index.html
          ${CMAKE_CURRENT_SOURCE_DIR}/style.css ${web_sources}
  COMMENT "web: bundling the live page into ${COHORT_WEB_DIR}"
  VERBATIM)
add_custom_target(web ALL DEPENDS ${web_outputs})
