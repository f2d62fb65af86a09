# swarm_report: summary.json, CSV tables, PNG figures and report.html from a
# TrialAnalysis (analysis).
add_library(swarm_report
  plot.cpp
  figures.cpp
  figure_files.cpp
  report_text.cpp
  report_file.cpp
  summary_json.cpp
  csv_tables.cpp
  html_report.cpp
  console_table.cpp
  report.cpp
)
target_compile_options(swarm_report PRIVATE ${SWARM_WARNINGS})
target_link_libraries(swarm_report PUBLIC swarm_analysis swarm_spec PRIVATE swarm_json swarm::opencv Threads::Threads)

swarm_add_test(report_test
  SOURCES
    plot_test.cpp
    report_test.cpp
  LIBS swarm_report swarm::opencv
  LABELS ground_station
)

