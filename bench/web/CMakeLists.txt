# The live page's frame rate (bench/web/web_fps.mjs): `cmake --build build --target web_fps`
# (also run by `make bench`). It needs node, the built page and /usr/bin/chromium.
if(NOT NODE_EXECUTABLE OR NOT NPM_EXECUTABLE)
  return()
endif()
configure_file(web_fps.mjs ${COHORT_WEB_NPM}/bench/web_fps.mjs COPYONLY)
add_custom_target(web_fps
  COMMAND ${NODE_EXECUTABLE} ${COHORT_WEB_NPM}/bench/web_fps.mjs $<TARGET_FILE:cohort> ${PROJECT_SOURCE_DIR} ${COHORT_WEB_DIR}
  DEPENDS web cohort
  USES_TERMINAL
  COMMENT "web_fps: the live page's frame rate in headless Chromium")
