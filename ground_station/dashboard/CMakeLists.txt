# swarm_dashboard: the web dashboard server (cpp-httplib) for live and finished
# trial logs. See README.md.

find_package(PkgConfig REQUIRED)
# Debian's cpp-httplib is a compiled library built with OpenSSL, zlib and
# Brotli support; its headers' class layouts depend on those defines, which
# pkg-config supplies.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# --- the page's assets, embedded into the binary at build time -------------
# Chart.js comes from Debian's libjs-chart.js (installed by ./swarm deps):
# embedded, so the dashboard works offline, needs no CDN and no file at run
# time. Without it the build still works and the page says what is missing.
set(SWARM_CHARTJS "/usr/share/javascript/chart.js/chart.min.js" CACHE FILEPATH
    "Chart.js UMD build to embed in the dashboard (Debian libjs-chart.js)")
set(chartjs_file ${SWARM_CHARTJS})
if(NOT EXISTS ${chartjs_file})
  message(WARNING "dashboard: ${SWARM_CHARTJS} not found (apt-get install libjs-chart.js, or ./swarm deps): "
                  "the dashboard's charts will show an error until it is installed and CMake re-run")
  set(chartjs_file ${CMAKE_CURRENT_SOURCE_DIR}/chart_missing.js)
endif()
set(web_dir ${PROJECT_SOURCE_DIR}/ground_station/web)
# The page's ES modules (app.js imports them), served as /js/NAME.js.
set(web_modules state format loader updates arena_panel coverage_chart robots_table fsm_panel events_panel)
set(web_assets
  "/index.html|text/html|${web_dir}/index.html"
  "/app.js|text/javascript|${web_dir}/app.js"
  "/style.css|text/css|${web_dir}/style.css"
  "/vendor/chart.min.js|text/javascript|${chartjs_file}"
)
set(web_asset_files ${web_dir}/index.html ${web_dir}/app.js ${web_dir}/style.css ${chartjs_file})
foreach(module IN LISTS web_modules)
  list(APPEND web_assets "/js/${module}.js|text/javascript|${web_dir}/js/${module}.js")
  list(APPEND web_asset_files ${web_dir}/js/${module}.js)
endforeach()
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp "-DASSETS=${web_assets}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  DEPENDS ${web_asset_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake
  COMMENT "Embedding the dashboard's web assets"
  VERBATIM)

add_library(swarm_dashboard
  query_params.cpp
  path_decimator.cpp
  fsm_timeline.cpp
  trial_model.cpp
  trial_json.cpp
  log_follower.cpp
  dashboard_server.cpp
  dashboard_command.cpp
  dashboard_run_observer.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp
)
target_compile_options(swarm_dashboard PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_dashboard
  PUBLIC swarm_analysis swarm_log swarm_subcommand
  PRIVATE swarm_common swarm_json swarm_sim PkgConfig::HTTPLIB spdlog::spdlog CLI11::CLI11 Threads::Threads)

add_executable(swarm-dashboard dashboard_main.cpp)
target_compile_options(swarm-dashboard PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm-dashboard PRIVATE swarm_dashboard swarm_common spdlog::spdlog CLI11::CLI11)

# --- tests ------------------------------------------------------------------
# Test logs are written with the recorder library (swarm_log), from a batch
# simulator run (swarm_sim) or the analysis library's synthetic trial.
add_library(swarm_dashboard_synthetic_log STATIC synthetic_log.cpp sim_log.cpp)
target_compile_options(swarm_dashboard_synthetic_log PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_dashboard_synthetic_log PUBLIC swarm_analysis PRIVATE swarm_log swarm_sim)

add_executable(dashboard_testlog synthetic_log_main.cpp)
target_compile_options(dashboard_testlog PRIVATE ${SWARM_WARNINGS})
target_link_libraries(dashboard_testlog PRIVATE swarm_dashboard_synthetic_log CLI11::CLI11)

swarm_add_test(dashboard_test
  SOURCES
    query_params_test.cpp
    path_decimator_test.cpp
    fsm_timeline_test.cpp
    log_follower_test.cpp
    trial_model_test.cpp
    dashboard_server_test.cpp
  LIBS swarm_dashboard swarm_dashboard_synthetic_log PkgConfig::HTTPLIB SQLite::SQLite3
  LABELS dashboard
)

# The browser test: Debian's chromium driven by playwright-core (npm ci in
# ground_station/web, done by ./swarm deps).
if(SWARM_BUILD_TESTS)
  find_program(NODE_EXECUTABLE node)
  if(NODE_EXECUTABLE)
    add_test(NAME dashboard_browser
      COMMAND ${NODE_EXECUTABLE} ${web_dir}/test/dashboard.test.mjs
              --server $<TARGET_FILE:swarm-dashboard>
              --testlog $<TARGET_FILE:dashboard_testlog>
              --out ${CMAKE_CURRENT_BINARY_DIR}/browser_test)
    # RUN_SERIAL: its 1 s live-latency check should not compete for the 2 cores.
    set_tests_properties(dashboard_browser PROPERTIES LABELS "dashboard;browser" TIMEOUT 300 RUN_SERIAL TRUE)
  else()
    message(WARNING "dashboard: node not found: the browser test (dashboard_browser) is not registered")
  endif()
endif()
