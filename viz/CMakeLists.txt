add_library(o4a_viz
  src/audit_report.cc
  src/colormap.cc
  src/image_io.cc
  src/map_figure.cc
  src/navigation_report.cc
  src/plot_figure.cc
  src/report_format.cc
  src/topology_report.cc
)
target_include_directories(o4a_viz PUBLIC include)
target_link_libraries(o4a_viz PUBLIC o4a_core nlohmann_json::nlohmann_json PRIVATE o4a_opencv)
o4a_set_warnings(o4a_viz)
